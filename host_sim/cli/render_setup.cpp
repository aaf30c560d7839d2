// host_sim/cli/render_setup.cpp - the render options shared by render, animate and the demo.
#include "cli/render_setup.hpp"

#include "mesh_io/load.hpp"
#include "scenes/scenes.hpp"

namespace q3d::sim {

void add_render_options(arg_parser& p, render_request& r, bool with_view) {
    p.choice_option("--scene", scene_names(), "built-in scene to render", &r.scene);
    p.string_option("--mesh", "FILE", "render an OBJ or STL file instead of a scene", &r.mesh_file);
    p.choice_option("--shading", {"flat", "gouraud", "phong", "combined", "adaptive"}, "shading method",
                    &r.shading);
    p.int_option("--k", "N", "combined shading: exact values every 2^N pixels", &r.k, 0, 8);
    p.double_option("--budget", "LSB", "adaptive shading: error budget in LSB of an 8-bit channel", &r.budget,
                    0.0, 255.0);
    p.size_option("--size", "image size in pixels", &r.width, &r.height, max_image_side);
    p.choice_option("--format", {"rgb565", "rgb888", "gray8"}, "pixel format rendered (PNG is RGB888 or gray)",
                    &r.format);
    p.int_option("--band", "LINES", "render in bands of this many lines (0: whole frame)", &r.band, 0,
                 max_image_side);
    p.choice_option("--cull", {"back", "none"}, "face culling", &r.cull);
    if (with_view)
        p.choice_option("--view", {"shaded", "overdraw", "depth", "normals"},
                        "what to show (overdraw: gray value = fragments written per pixel)", &r.view);
    p.uint_option("--seed", "N", "random seed (the fan scene's spokes)", &r.seed);
    p.flag("--reference", "render with the double-precision reference instead of lib/", &r.reference);
}

int check_render_request(const arg_parser& p, const render_request& r) {
    if (p.given("--scene") && p.given("--mesh")) return p.usage_error("--scene and --mesh exclude each other");
    if (r.view == "overdraw" && r.reference) return p.usage_error("--view overdraw counts lib/ fragments; drop --reference");
    return -1;
}

render_options to_render_options(const render_request& r) {
    render_options o;
    const char* shadings[] = {"flat", "gouraud", "phong", "combined", "adaptive"};
    for (int i = 0; i < 5; ++i)
        if (r.shading == shadings[i]) o.shading = static_cast<shading_mode>(i);
    o.format = r.format == "rgb565" ? pixel_format::rgb565 : r.format == "gray8" ? pixel_format::gray8 : pixel_format::rgb888;
    o.view = r.view == "overdraw" ? view_mode::overdraw
             : r.view == "depth"  ? view_mode::depth
             : r.view == "normals" ? view_mode::normals
                                   : view_mode::shaded;
    o.k = r.k;
    o.budget_lsb = r.budget;
    o.width = r.width;
    o.height = r.height;
    o.band_lines = r.band;
    o.cull_back = r.cull == "back";
    o.seed = r.seed;
    o.reference = r.reference;
    return o;
}

bool load_request_mesh(const render_request& r, host_mesh& mesh, std::string& err) {
    if (r.mesh_file.empty()) return make_scene_mesh(r.scene, r.seed, mesh, err);
    std::vector<std::string> warnings;
    const bool ok = load_mesh(r.mesh_file, mesh, warnings, err);
    for (const std::string& w : warnings) warn(w);
    return ok;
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
