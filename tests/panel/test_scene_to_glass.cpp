// A real scene through lib/ band by band, each finished band streamed straight to the virtual panel
// (no full framebuffer on the panel side), against the same scene rendered into a full framebuffer.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "panel/panel_bus.hpp"
#include "panel_scene.hpp"
#include "q3d/band.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/panels.hpp"
#include "render/draw_modes.hpp"
#include "render/scene_setup.hpp"
#include "scenes/scenes.hpp"

namespace {

using namespace q3d::ports;

template <class F>
void scene_case(const panel_config& cfg, orientation o, const char* scene, int band_lines) {
    SCOPED_TRACE(std::string(cfg.controller) + " " + cfg.variant + " rotation " + std::to_string(o.rotation) + " " + scene);
    q3d::sim::virtual_panel panel(*q3d::sim::find_panel_model(cfg.controller, cfg.width, cfg.height));
    q3d::sim::panel_bus bus(panel);
    panel_driver<q3d::sim::panel_bus> drv(bus, cfg);
    ASSERT_EQ(drv.init(o), q3d::status::ok);
    const int w = drv.width(), h = drv.height();

    q3d::sim::host_mesh mesh;
    std::string err;
    ASSERT_TRUE(q3d::sim::make_scene_mesh(scene, 1, mesh, err)) << err;
    q3d::sim::scene_params sp;
    sp.width = w;
    sp.height = h;
    sp.turn = 5000;
    q3d::sim::scene_setup s;
    ASSERT_TRUE(q3d::sim::make_scene_setup(mesh, sp, s, err)) << err;
    q3d::sim::mode_params mp;
    q3d::sim::vertex_caches vc(s.mesh.vertex_count);
    const F black = F::from_rgb8(0, 0, 0);

    std::vector<F> full(std::size_t(w) * std::size_t(h), black);
    std::vector<std::uint16_t> z(full.size(), 0xFFFF);
    q3d::framebuffer<F> fb(full.data(), w, h);
    q3d::depth_buffer depth(z.data(), w, h);
    ASSERT_EQ(q3d::sim::draw_mode(s, s.cfg, mp, fb, &depth, vc), q3d::status::ok);
    std::size_t lit = 0;
    for (const F& p : full) lit += p != black ? 1u : 0u;
    EXPECT_GT(lit, full.size() / 20) << "the scene should cover a good part of the frame";

    std::vector<F> band(std::size_t(w) * std::size_t(band_lines));
    std::vector<std::uint16_t> zband(band.size());
    band_sink<q3d::sim::panel_bus> sink(drv);
    const q3d::status st = q3d::render_bands<F>(
        w, h, band_lines, band.data(), zband.data(),
        [&](q3d::framebuffer<F>& b, q3d::depth_buffer* d) {
            q3d::clear(b, black);
            q3d::draw_config c = s.cfg;
            c.raster.clip = b.bounds();
            return q3d::sim::draw_mode(s, c, mp, b, d, vc);
        },
        sink.callback<F>());
    ASSERT_EQ(st, q3d::status::ok);
    panel.end_of_stream();
    EXPECT_TRUE(panel.errors().empty()) << panel.error_report();
    const auto want = q3d::test::expected_glass(q3d::test::to_image(full.data(), w, h), o.rotation, o.mirror_x);
    EXPECT_EQ(q3d::test::first_difference(panel.glass(), want), -1);
}

TEST(PanelSceneToGlass, TeapotBandByBandEqualsTheFullFrame) {
    scene_case<q3d::rgb565_be>(st7789::panel_240x240, {0, false}, "teapot", 16);
    scene_case<q3d::rgb565_be>(st7789::panel_135x240, {1, false}, "torus", 10);
    scene_case<q3d::rgb565_be>(st7735::panel_80x160, {2, true}, "sphere", 8);
    scene_case<q3d::rgb666>(ili9488::panel_320x480, {3, false}, "cube", 32);
}

} // namespace
