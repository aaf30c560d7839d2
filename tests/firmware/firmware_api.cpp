// A firmware-style translation unit that instantiates the public API the way an application would:
// every shading mode for every feature set (with and without depth), band rendering streamed to an
// ST7789 through the MCU HAL bus, partial updates, 2D overlays and text, the test pattern and the math
// core. check_objects.sh inspects this object: header-only code is checked only where instantiated.
#include <cstdint>

#include "fw_scene.hpp"
#include "q3d/draw2d.hpp"
#include "q3d/font.hpp"
#include "q3d/math/normalize.hpp"
#include "q3d/math/orthonormal.hpp"
#include "q3d/math/pow.hpp"
#include "q3d/math/recip.hpp"
#include "q3d/math/rsqrt.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/controllers/st7789.hpp"
#include "q3d/ports/mcu/hal_bus.hpp"
#include "q3d/ports/partial.hpp"
#include "q3d/ports/test_pattern.hpp"
#include "q3d/raster/rasterize.hpp"
#include "q3d/raster/solid_shader.hpp"
#include "q3d/meshes/cube.hpp"
#include "q3d/meshes/icosphere.hpp"
#include "q3d/scene.hpp"

namespace fw {

// One draw through the front door in a mode chosen at run time, the kernel's features once per draw
// (shade/select.hpp).
template <class Target, class Depth>
q3d::status draw_scene(scene<>& sc, q3d::shading md, int k, Target& t, Depth* z) {
    sc.mode = md;
    sc.segment_k = k;
    sc.budget_q8 = 256u;
    return q3d::draw(sc, t, z);
}

// The application loop body: render a frame in 16-line bands, overlay a label, stream to the panel.
q3d::status frame_to_panel(scene<>& sc, const q3d::ports::mcu_hal& hal, q3d::shading md, std::uint32_t* row_hashes,
                           q3d::rgb565_be* color, std::uint16_t* depth) {
    q3d::ports::hal_bus bus(hal);
    q3d::ports::panel_driver<q3d::ports::hal_bus> panel(bus, q3d::ports::st7789::panel_240x240);
    q3d::status s = panel.init();
    if (s != q3d::status::ok) return s;
    q3d::ports::row_hash_diff<q3d::rgb565_be> diff(row_hashes, 240, 240);
    q3d::ports::diff_band_sink<q3d::ports::hal_bus, q3d::ports::row_hash_diff<q3d::rgb565_be>> sink(panel, diff);
    return q3d::render_bands<q3d::rgb565_be>(
        240, 240, 16, color, depth,
        [&](q3d::framebuffer<q3d::rgb565_be>& band, q3d::depth_buffer* z) {
            q3d::clear(band, q3d::rgb565_be::from_rgb8(0, 0, 0));
            const q3d::status d = z != nullptr ? draw_scene(sc, md, 3, band, z)
                                               : draw_scene(sc, md, 3, band, static_cast<q3d::no_depth*>(nullptr));
            q3d::draw_text(band, 4, 4, "q3d 30 fps", q3d::rgb565_be::from_rgb8(255, 255, 0), 1);
            return d;
        },
        [&](const q3d::framebuffer<q3d::rgb565_be>& band) { return sink(band); });
}

q3d::status pattern_to_panel(const q3d::ports::mcu_hal& hal, q3d::rgb565_be* color) {
    q3d::ports::hal_bus bus(hal);
    q3d::ports::panel_driver<q3d::ports::hal_bus> panel(bus, q3d::ports::st7789::panel_240x240);
    q3d::status s = panel.init();
    if (s != q3d::status::ok) return s;
    q3d::ports::band_sink<q3d::ports::hal_bus> sink(panel);
    return q3d::render_bands<q3d::rgb565_be>(
        240, 240, 8, color, nullptr,
        [](q3d::framebuffer<q3d::rgb565_be>& band, q3d::depth_buffer*) {
            q3d::ports::draw_test_pattern(band, 240, 240);
            return q3d::draw_line(band, 0, 0, 239, 239, q3d::rgb565_be::from_rgb8(255, 255, 255));
        },
        sink.callback<q3d::rgb565_be>());
}

// The rasterizer alone with the solid shader, in the 18-bit and gray formats.
template <class F>
q3d::status solid_triangle(F* px, std::uint16_t* zbuf, const q3d::screen_vertex<0> (&v)[3]) {
    q3d::framebuffer<F> fb(px, 64, 64);
    q3d::depth_buffer depth(zbuf, 64, 64);
    q3d::solid_shader<q3d::framebuffer<F>, q3d::depth_buffer> sh(fb, depth, F::from_rgb8(1, 2, 3));
    q3d::raster_config cfg;
    cfg.clip = fb.bounds();
    return q3d::rasterize_triangle<0>(v[0], v[1], v[2], cfg, sh);
}

template q3d::status solid_triangle<q3d::rgb666>(q3d::rgb666*, std::uint16_t*, const q3d::screen_vertex<0> (&)[3]);
template q3d::status solid_triangle<q3d::gray8>(q3d::gray8*, std::uint16_t*, const q3d::screen_vertex<0> (&)[3]);
template q3d::status solid_triangle<q3d::rgb888>(q3d::rgb888*, std::uint16_t*, const q3d::screen_vertex<0> (&)[3]);

std::int32_t math_core(std::int32_t a, std::int32_t b, q3d::mat3& m) {
    const auto x = q3d::q16_16::from_raw(a), y = q3d::q16_16::from_raw(b);
    const q3d::vec3_n n = q3d::normalize_n(a >> 16, b >> 16, 3);
    const q3d::status s = q3d::orthonormalize(m);
    return (x * y).raw() + mul_sat(x, y).raw() + n.x.raw() + static_cast<std::int32_t>(q3d::pow_unit_int(
               static_cast<std::uint32_t>(b) & 0x7FFFu, 64)) + static_cast<std::int32_t>(q3d::rsqrt32(
               static_cast<std::uint32_t>(a)).m) + (s == q3d::status::ok ? 1 : 0);
}

// The front door (scene.hpp) as firmware uses it: an icosphere into static arrays, framed, every mode
// chosen at run time, in bands, with the memory of the fast path.
q3d::status scene_front_door(q3d::rgb565_be* color, std::uint16_t* depth, std::uint16_t turn, q3d::shading md) {
    static std::int16_t pos[3 * 162], nrm[3 * 162];
    static std::uint16_t idx[3 * 320];
    alignas(4) static std::uint8_t vertex_ram[q3d::scene_vertex_bytes(162)];
    static std::uint16_t bins[q3d::scene_bin_entries(320, 240, 8)];
    static q3d::scene<2, 9> sc;
    sc.memory = {vertex_ram, sizeof vertex_ram, bins, sizeof bins / sizeof bins[0]};
    q3d::status s = q3d::meshes::make_icosphere(4, pos, nrm, idx, 162, 320, sc.model);
    if (turn & 1u) sc.model = q3d::meshes::cube();
    sc.yaw = turn;
    sc.mode = md;
    if (s == q3d::status::ok) s = q3d::prepare(sc, 240, 240);
    if (s != q3d::status::ok) return s;
    return q3d::draw_bands(sc, color, depth, 8, [](const q3d::framebuffer<q3d::rgb565_be>&) { return q3d::status::ok; });
}

} // namespace fw
