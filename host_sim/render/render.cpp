// host_sim/render/render.cpp - render(): a scene through lib/ (or the reference) into an image.
#include "render/render.hpp"

#include <string>
#include <vector>

#include "q3d/band.hpp"
#include "q3d/depth.hpp"
#include "q3d/pixel.hpp"
#include "reference/reference.hpp"
#include "render/draw_modes.hpp"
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

// The shaded view in one pixel format, full frame or in bands of o.band_lines rows.
template <class Format>
bool render_shaded(const scene_setup& s, const render_options& o, image_rgb& out, std::string& err) {
    const int w = s.cfg.width, h = s.cfg.height;
    const Format black = Format::from_rgb8(0, 0, 0);
    std::vector<Format> px(std::size_t(w) * std::size_t(h), black);
    vertex_caches vc(s.mesh.vertex_count);
    const mode_params mp = mode_params_of(o);
    status st = status::ok;
    if (o.band_lines <= 0) {
        std::vector<std::uint16_t> z(px.size(), 0xFFFF);
        framebuffer<Format> fb(px.data(), w, h);
        depth_buffer depth(z.data(), w, h);
        st = draw_mode(s, s.cfg, mp, fb, &depth, vc);
    } else {
        const int lines = o.band_lines < h ? o.band_lines : h;
        std::vector<Format> band(std::size_t(w) * std::size_t(lines));
        std::vector<std::uint16_t> zband(band.size());
        st = render_bands<Format>(
            w, h, lines, band.data(), zband.data(),
            [&](framebuffer<Format>& b, depth_buffer* d) {
                for (int y = b.bounds().y0; y < b.bounds().y1; ++y) b.fill_span(0, y, w, black);
                draw_config cfg = s.cfg;
                cfg.raster.clip = b.bounds();
                return draw_mode(s, cfg, mp, b, d, vc);
            },
            [&](const framebuffer<Format>& b) {
                for (int y = b.bounds().y0; y < b.bounds().y1; ++y)
                    for (int x = 0; x < w; ++x) px[std::size_t(y) * std::size_t(w) + std::size_t(x)] = b.at(x, y);
                return status::ok;
            });
    }
    if (st != status::ok) {
        err = std::string("render: ") + to_string(st);
        return false;
    }
    out = image_rgb(w, h);
    for (std::size_t i = 0; i < px.size(); ++i) out.pixels[i] = px[i].to_rgb8();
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
