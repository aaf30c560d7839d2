// apps/q3d-sim/render_setup.cpp - the render options shared by render, animate and the demo.
#include "render_setup.hpp"

#include <iterator>

#include "mesh_io/closed.hpp"
#include "mesh_io/load.hpp"
#include "render/blank.hpp"
#include "render/scene_setup.hpp"
#include "scenes/scenes.hpp"

namespace q3d::sim {

void add_render_options(arg_parser& p, render_request& r, bool with_view) {
    p.choice_option("--scene", scene_names(), "built-in scene to render", &r.scene);
    p.string_option("--mesh", "FILE",
                    "render a mesh file instead of a scene (glTF, FBX, COLLADA, PLY, 3DS, OFF, OBJ, STL, ...)",
                    &r.mesh_file);
    add_mesh_file_options(p, r.file);
    p.choice_option("--shading", {std::begin(shading_mode_names), std::end(shading_mode_names)},
                    "shading method (rows_combined: combined along screen rows; directional lights only)",
                    &r.shading);
    p.int_option("--k", "N", "combined and rows_combined shading: exact values every 2^N pixels", &r.k, 0, 8);
    p.double_option("--budget", "LSB", "adaptive shading: error budget in LSB of an 8-bit channel", &r.budget,
                    0.0, 255.0);
    p.size_option("--size", "image size in pixels", &r.width, &r.height, max_image_side);
    p.choice_option("--format", {"rgb565", "rgb666", "rgb888", "gray8"}, "pixel format rendered (PNG is RGB888 or gray)",
                    &r.format);
    p.int_option("--band", "LINES", "render in bands of this many lines (0: whole frame)", &r.band, 0,
                 max_image_side);
    p.choice_option("--cull", {"auto", "back", "none"},
                    "face culling (auto: back for scenes and closed meshes, none + two-sided lighting for open ones)",
                    &r.cull);
    add_camera_options(p, r);
    if (with_view)
        p.choice_option("--view", {"shaded", "overdraw", "depth", "normals"},
                        "what to show (overdraw: gray value = fragments that passed the depth test per pixel)",
                        &r.view);
    p.uint_option("--seed", "N", "random seed (the fan scene's spokes)", &r.seed);
    p.flag("--reference", "render with the double-precision reference instead of lib/", &r.reference);
    p.flag("--local-viewer", "light with the viewer at the eye (V per point) instead of at infinity", &r.local_viewer);
    p.int_option("--fill-lights", "N",
                 "add N directional fill lights to the key light (a cool one from the right, a warm one from below)",
                 &r.fill_lights, 0, max_fill_lights);
    p.flag("--no-point-light", "drop the scenes' point light (directional lights only)", &r.no_point_light);
}

void add_camera_options(arg_parser& p, render_request& r) {
    p.double_option("--yaw", "DEG", "camera turned about the vertical axis (positive: from the right)", &r.yaw,
                    -360, 360);
    p.double_option("--pitch", "DEG", "camera raised (positive: looking down on the model)", &r.pitch, -90, 90);
    p.double_option("--roll", "DEG", "camera turned about its view axis", &r.roll, -360, 360);
    p.double_option("--distance", "R", "eye distance in bounding radii (0: the bounding sphere fills the view)",
                    &r.distance, 0, 1000);
    p.double_option("--fov", "DEG", "vertical field of view", &r.fov, 1, 170);
}

int check_render_request(const arg_parser& p, render_request& r) {
    if (p.given("--scene") && p.given("--mesh")) return p.usage_error("--scene and --mesh exclude each other");
    if (r.view == "overdraw" && r.reference) return p.usage_error("--view overdraw counts lib/ fragments; drop --reference");
    if (r.reference && p.given("--format") && r.format != "rgb888")
        return p.usage_error("--reference renders rgb888 only; drop --format " + r.format);
    if (p.given("--k") && r.shading != "combined" && r.shading != "rows_combined")
        return p.usage_error("--k sets combined shading's segments; add --shading combined");
    if (r.shading == "rows_combined" && (!r.no_point_light || r.local_viewer))
        return p.usage_error("--shading rows_combined lights with directional lights and a viewer at infinity: add "
                             "--no-point-light and drop --local-viewer");
    if (p.given("--budget") && r.shading != "adaptive")
        return p.usage_error("--budget sets adaptive shading's error budget; use --shading adaptive");
    for (const char* o : {"--meshes", "--loader", "--crease", "--max-triangles", "--max-error"})
        if (p.given(o) && r.mesh_file.empty())
            return p.usage_error(std::string(o) + " reads a mesh file; add --mesh FILE");
    for (const char* o : {"--yaw", "--pitch", "--roll", "--distance", "--fov"}) r.camera_given |= p.given(o);
    for (const char* o : {"--yaw", "--pitch", "--roll"}) r.direction_given |= p.given(o);
    r.quiet = p.quiet();
    r.camera_given |= r.axis != "y";
    return -1;
}

render_options to_render_options(const render_request& r, const host_mesh& mesh) {
    render_options o;
    for (int i = 0; i < shading_mode_count; ++i)
        if (r.shading == shading_mode_names[i]) o.shading = static_cast<shading_mode>(i);
    o.format = r.format == "rgb565"   ? pixel_format::rgb565
               : r.format == "rgb666" ? pixel_format::rgb666
               : r.format == "gray8"  ? pixel_format::gray8
                                      : pixel_format::rgb888;
    o.view = r.view == "overdraw" ? view_mode::overdraw
             : r.view == "depth"  ? view_mode::depth
             : r.view == "normals" ? view_mode::normals
                                   : view_mode::shaded;
    o.k = r.k;
    o.budget_lsb = r.budget;
    o.width = r.width;
    o.height = r.height;
    o.band_lines = r.band;
    const bool open = r.cull == "auto" && !r.mesh_file.empty() && !is_closed(mesh);
    o.cull_back = r.cull == "back" || (r.cull == "auto" && !open);
    o.two_sided = open;
    o.turn_axis = r.axis == "x" ? 0 : r.axis == "z" ? 2 : 1;
    o.camera.framed = !r.mesh_file.empty() || r.camera_given;
    o.camera.yaw = r.yaw;
    o.camera.pitch = r.pitch;
    o.camera.roll = r.roll;
    o.camera.distance = r.distance;
    o.camera.fov = r.fov;
    o.camera.face_thin = !r.mesh_file.empty() && !r.direction_given;
    o.seed = r.seed;
    o.reference = r.reference;
    o.local_viewer = r.local_viewer;
    o.fill_lights = r.fill_lights;
    o.point_light = !r.no_point_light;
    return o;
}

bool load_request_mesh(const render_request& r, host_mesh& mesh, std::string& err) {
    if (r.mesh_file.empty()) return make_scene_mesh(r.scene, r.seed, mesh, err);
    const bool ok = load_mesh_file(r.mesh_file, r.file, r.quiet, mesh, err);
    if (ok && !mesh.colors.empty())
        warn(r.mesh_file + ": the vertex colours are ignored: the shading uses the material's colour");
    return ok;
}

bool warn_blank(const std::string& what, const host_mesh& mesh, const render_options& opt, const image_rgb& img) {
    const std::string w = blank_warning(what, mesh, opt, img);
    if (!w.empty()) warn(w);
    return !w.empty();
}

std::string request_stem(const render_request& r) {
    if (r.mesh_file.empty()) return r.scene;
    std::string s = r.mesh_file;
    const std::size_t slash = s.find_last_of('/');
    if (slash != std::string::npos) s = s.substr(slash + 1);
    const std::size_t dot = s.find_last_of('.');
    if (dot != std::string::npos && dot > 0) s = s.substr(0, dot);
    return s.empty() ? "mesh" : s;
}

} // namespace q3d::sim
