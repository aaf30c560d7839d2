// host_sim/render/render_shaded.hpp - the shaded view of a scene through lib/ in one pixel format,
// full frame or in bands (render.cpp's render() picks the format).
//
// Each format is compiled in its own file (render_shaded_<format>.cpp, an explicit instantiation):
// one format instantiates every shading mode for all 16 feature sets, and the four in one file made it
// the build's slowest file by far under ASan + UBSan; four files can build in parallel.
#pragma once
#include <string>
#include <vector>

#include "q3d/band.hpp"
#include "q3d/depth.hpp"
#include "q3d/pixel.hpp"
#include "render/draw_modes.hpp"

namespace q3d::sim {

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

extern template bool render_shaded<rgb565>(const scene_setup&, const render_options&, image_rgb&, std::string&);
extern template bool render_shaded<rgb888>(const scene_setup&, const render_options&, image_rgb&, std::string&);
extern template bool render_shaded<gray8>(const scene_setup&, const render_options&, image_rgb&, std::string&);
extern template bool render_shaded<rgb666>(const scene_setup&, const render_options&, image_rgb&, std::string&);

} // namespace q3d::sim
