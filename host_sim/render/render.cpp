// host_sim/render/render.cpp - render(): a scene through lib/ (or the reference) into an image.
#include "render/render.hpp"

#include "reference/reference.hpp"
#include "render/draw_modes.hpp"
#include "render/render_shaded.hpp"
#include "render/views.hpp"

namespace q3d::sim {

namespace {

bool check_options(const render_options& o, std::string& err) {
    if (o.width <= 0 || o.height <= 0 || o.width > 4096 || o.height > 4096) {
        err = "size must be 1..4096 on each side";
        return false;
    }
    if (o.k < 0 || o.k > shade::max_segment_k) {
        err = "k must be 0.." + std::to_string(shade::max_segment_k);
        return false;
    }
    if (!(o.budget_lsb >= 0.0 && o.budget_lsb <= 255.0)) {
        err = "budget must be 0..255 LSB";
        return false;
    }
    if (o.band_lines < 0) {
        err = "band lines must be >= 0";
        return false;
    }
    if (o.reference && (o.view != view_mode::shaded || o.format != pixel_format::rgb888)) {
        err = "the reference renders the shaded view in rgb888 only";
        return false;
    }
    return true;
}

} // namespace

mode_params mode_params_of(const render_options& o) {
    mode_params mp;
    mp.mode = o.shading;
    mp.k = o.k;
    const double q = o.budget_lsb * 256.0 + 0.5;
    mp.budget_q8 = q <= 0.0 ? 0u : static_cast<std::uint32_t>(q);
    return mp;
}

scene_params scene_params_of(const render_options& o) {
    scene_params p;
    p.width = o.width;
    p.height = o.height;
    p.turn = o.turn;
    p.shininess = o.shininess;
    p.point_light = o.point_light;
    p.local_viewer = o.local_viewer;
    p.fill_lights = o.fill_lights;
    p.cull_back = o.cull_back;
    p.two_sided = o.two_sided;
    p.turn_axis = o.turn_axis;
    p.camera = o.camera;
    return p;
}

bool render(const host_mesh& mesh, const render_options& opt, image_rgb& out, std::string& err) {
    if (!check_options(opt, err)) return false;
    scene_setup s;
    if (!make_scene_setup(mesh, scene_params_of(opt), s, err)) return false;
    switch (opt.view) {
    case view_mode::overdraw: {
        image_gray g;
        if (!render_overdraw_view(s, g, err)) return false;
        out = gray_to_rgb(g);
        return true;
    }
    case view_mode::depth: {
        image_gray g;
        if (!render_depth_view(s, g, err)) return false;
        out = gray_to_rgb(g);
        return true;
    }
    case view_mode::normals: return render_normals_view(s, out, err);
    case view_mode::shaded: break;
    }
    if (opt.reference) return render_reference(s, out, err);
    switch (opt.format) {
    case pixel_format::rgb565: return render_shaded<rgb565>(s, opt, out, err);
    case pixel_format::rgb888: return render_shaded<rgb888>(s, opt, out, err);
    case pixel_format::gray8: return render_shaded<gray8>(s, opt, out, err);
    case pixel_format::rgb666: return render_shaded<rgb666>(s, opt, out, err);
    }
    err = "unknown pixel format";
    return false;
}

bool render_overdraw(const host_mesh& mesh, const render_options& opt, image_gray& out, std::string& err) {
    if (!check_options(opt, err)) return false;
    scene_setup s;
    if (!make_scene_setup(mesh, scene_params_of(opt), s, err)) return false;
    return render_overdraw_view(s, out, err);
}

} // namespace q3d::sim
