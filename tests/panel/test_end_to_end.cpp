// End to end: every controller, size variant, rotation and mirror. A scene is rendered band by band
// (render_bands) through the real driver into the virtual panel; the glass must equal the frame
// rendered directly into a full framebuffer, pixel for pixel, turned as the orientation says, and the
// panel must report no protocol error.
#include <gtest/gtest.h>

#include <string>
#include <type_traits>
#include <vector>

#include "panel/panel_bus.hpp"
#include "panel_scene.hpp"
#include "q3d/band.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/panels.hpp"
#include "q3d/ports/test_pattern.hpp"

namespace {

using namespace q3d::ports;
using q3d::sim::image_rgb;

// Returns whether the glass matched (failures are also reported unless expect_match is false).
template <class F>
bool run_case(const panel_config& cfg, orientation o, int band_lines, bool pattern, bool expect_match = true) {
    const std::string what = std::string(cfg.controller) + " " + cfg.variant + " rotation " +
                             std::to_string(o.rotation) + (o.mirror_x ? " mirrored" : "") + " bands " +
                             std::to_string(band_lines) + (pattern ? " pattern" : " scene");
    SCOPED_TRACE(what);
    const q3d::sim::panel_model* model = q3d::sim::find_panel_model(cfg.controller, cfg.width, cfg.height);
    EXPECT_NE(model, nullptr);
    if (model == nullptr) return false;
    q3d::sim::virtual_panel panel(*model);
    q3d::sim::panel_bus bus(panel);
    panel_driver<q3d::sim::panel_bus> drv(bus, cfg);
    EXPECT_EQ(drv.init(o), q3d::status::ok);
    const int w = drv.width(), h = drv.height();

    auto draw = [&](q3d::framebuffer<F>& t) {
        if (pattern) {
            draw_test_pattern(t, w, h);
            return q3d::status::ok;
        }
        return q3d::test::draw_scene(t, w, h);
    };
    std::vector<F> full(std::size_t(w) * std::size_t(h));
    q3d::framebuffer<F> direct(full.data(), w, h);
    EXPECT_EQ(draw(direct), q3d::status::ok);

    std::vector<F> band(std::size_t(w) * std::size_t(band_lines));
    band_sink<q3d::sim::panel_bus> sink(drv);
    const q3d::status s = q3d::render_bands<F>(
        w, h, band_lines, band.data(), nullptr, [&](q3d::framebuffer<F>& b, q3d::depth_buffer*) { return draw(b); },
        sink.callback<F>());
    EXPECT_EQ(s, q3d::status::ok);
    panel.end_of_stream();
    EXPECT_TRUE(panel.errors().empty()) << panel.error_report();

    // Colours as the wire carries them: what the panel's format keeps of F.
    image_rgb logical = q3d::test::to_image(full.data(), w, h);
    if (cfg.bytes_per_pixel() == 2 && !std::is_same_v<F, q3d::rgb565_be> && !std::is_same_v<F, q3d::rgb565>)
        for (q3d::rgb8& c : logical.pixels) c = q3d::rgb565::from_rgb8(c.r, c.g, c.b).to_rgb8();
    if (cfg.bytes_per_pixel() == 3 && !std::is_same_v<F, q3d::rgb666>)
        for (q3d::rgb8& c : logical.pixels) c = q3d::rgb666::from_rgb8(c.r, c.g, c.b).to_rgb8();
    const image_rgb want = q3d::test::expected_glass(logical, o.rotation, o.mirror_x);
    const image_rgb got = panel.glass();
    const long diff = q3d::test::first_difference(got, want);
    if (expect_match) {
        EXPECT_EQ(diff, -1) << "first difference at glass pixel (" << diff % want.width << ", " << diff / want.width << ")";
    }
    return diff == -1;
}

TEST(PanelEndToEnd, EveryControllerVariantRotationAndMirror) {
    for (const panel_config* cfg : builtin_panels) {
        for (std::uint8_t r = 0; r < 4; ++r) {
            for (bool mirror : {false, true}) {
                if (cfg->bytes_per_pixel() == 3) run_case<q3d::rgb666>(*cfg, {r, mirror}, 16, false);
                else run_case<q3d::rgb565_be>(*cfg, {r, mirror}, 16, false);
            }
        }
    }
}

TEST(PanelEndToEnd, TestPatternOnEveryControllerAndRotation) {
    for (const panel_config* cfg : builtin_panels)
        for (std::uint8_t r = 0; r < 4; ++r) run_case<q3d::rgb565_be>(*cfg, {r, false}, 7, true);
}

TEST(PanelEndToEnd, ConvertedFormatsAndOddBandHeights) {
    run_case<q3d::rgb888>(st7789::panel_135x240, {1, false}, 13, false);
    run_case<q3d::rgb565>(st7735::panel_80x160, {3, true}, 1, false);
    run_case<q3d::rgb565_be>(ili9488::panel_320x480, {2, false}, 480, false);  // 565 into the 18-bit panel
    run_case<q3d::rgb888>(gc9a01::panel_240x240, {0, true}, 240, false);
}

// The comparison can fail: each classic mistake in the constants gives a different glass.
TEST(PanelEndToEnd, WrongConstantsAreCaught) {
    panel_config off = st7789::panel_135x240;
    off.offsets[1] = {40, 52};  // the off-by-one users keep hitting (rotation 1 wants 40/53)
    EXPECT_FALSE(run_case<q3d::rgb565_be>(off, {1, false}, 16, false, false));
    panel_config bgr = ili9341::panel_240x320;
    bgr.madctl[0] = static_cast<std::uint8_t>(bgr.madctl[0] & ~dcs::madctl_bgr);
    EXPECT_FALSE(run_case<q3d::rgb565_be>(bgr, {0, false}, 16, true, false));
    panel_config inv = st7789::panel_240x240;
    inv.invert = false;
    EXPECT_FALSE(run_case<q3d::rgb565_be>(inv, {0, false}, 16, true, false));
    panel_config rot = gc9a01::panel_240x240;
    rot.madctl[1] = rot.madctl[3];
    EXPECT_FALSE(run_case<q3d::rgb565_be>(rot, {1, false}, 16, true, false));
    panel_config row80 = st7789::panel_240x240;
    row80.offsets[2] = {0, 0};  // forgetting the +80 of rotation 2
    EXPECT_FALSE(run_case<q3d::rgb565_be>(row80, {2, false}, 16, true, false));
}

} // namespace
