// Golden byte streams: each controller's init and each orientation's MADCTL + window, as a logic
// analyser would see them. The files in golden/ were produced by this test with Q3D_UPDATE_GOLDEN=1
// and reviewed by hand against the datasheets; the classic traps are also asserted explicitly below,
// independently of the files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "panel_log.hpp"
#include "q3d/ports/driver.hpp"
#include "q3d/ports/panels.hpp"

namespace {

using namespace q3d::ports;
using q3d::test::recorder;

std::string golden_stream(const panel_config& cfg) {
    recorder rec;
    panel_driver<recording_bus> drv(rec.bus, cfg);
    std::string out = "# " + std::string(cfg.controller) + " " + cfg.variant + ": init, rotation 0\n";
    EXPECT_EQ(drv.init({0, false}), q3d::status::ok);
    out += rec.text();
    for (std::uint8_t r = 0; r < 4; ++r) {
        for (bool mirror : {false, true}) {
            rec.bus.clear();
            EXPECT_EQ(drv.set_orientation({r, mirror}), q3d::status::ok);
            EXPECT_EQ(drv.set_window({0, 0, drv.width(), drv.height()}), q3d::status::ok);
            out += "# rotation " + std::to_string(r) + (mirror ? " mirrored" : "") + ": MADCTL, full window\n";
            out += rec.text();
        }
    }
    return out;
}

std::string golden_path(const panel_config& cfg) {
    return std::string(Q3D_PANEL_GOLDEN_DIR) + "/" + cfg.controller + "_" + cfg.variant + ".txt";
}

TEST(PanelGolden, InitAndRotationStreamsMatchTheGoldenFiles) {
    const bool update = std::getenv("Q3D_UPDATE_GOLDEN") != nullptr;
    for (const panel_config* cfg : builtin_panels) {
        SCOPED_TRACE(golden_path(*cfg));
        const std::string got = golden_stream(*cfg);
        if (update) {
            std::ofstream(golden_path(*cfg)) << got;
            continue;
        }
        std::ifstream in(golden_path(*cfg));
        ASSERT_TRUE(in.good()) << "missing golden file; run with Q3D_UPDATE_GOLDEN=1 and review it";
        std::stringstream want;
        want << in.rdbuf();
        EXPECT_EQ(got, want.str());
    }
}

// The window bytes of one orientation: CASET and RASET starts and ends.
struct window_bytes {
    int xs, xe, ys, ye;
};

window_bytes full_window(const panel_config& cfg, orientation o) {
    recorder rec;
    panel_driver<recording_bus> drv(rec.bus, cfg);
    EXPECT_EQ(drv.set_orientation(o), q3d::status::ok);
    rec.bus.clear();
    EXPECT_EQ(drv.set_window({0, 0, drv.width(), drv.height()}), q3d::status::ok);
    const std::uint16_t* l = rec.bus.log();
    EXPECT_EQ(rec.bus.size(), 11u);
    EXPECT_EQ(l[0], recording_bus::c(0x2A));
    EXPECT_EQ(l[5], recording_bus::c(0x2B));
    EXPECT_EQ(l[10], recording_bus::c(0x2C));
    auto word = [&](int i) { return ((l[i] & 0xFF) << 8) | (l[i + 1] & 0xFF); };
    return {word(1), word(3), word(6), word(8)};
}

TEST(PanelGolden, St7789_135x240OffsetsPerRotation) {
    const int want[4][2] = {{52, 40}, {40, 53}, {53, 40}, {40, 52}};  // col/row by rotation
    for (std::uint8_t r = 0; r < 4; ++r) {
        const window_bytes w = full_window(st7789::panel_135x240, {r, false});
        const int lw = (r & 1) ? 240 : 135, lh = (r & 1) ? 135 : 240;
        EXPECT_EQ(w.xs, want[r][0]) << "rotation " << int(r);
        EXPECT_EQ(w.ys, want[r][1]) << "rotation " << int(r);
        EXPECT_EQ(w.xe, want[r][0] + lw - 1);
        EXPECT_EQ(w.ye, want[r][1] + lh - 1);
    }
}

TEST(PanelGolden, St7789_240x240RowOffsetOnlyInRotations2And3) {
    const window_bytes r0 = full_window(st7789::panel_240x240, {0, false});
    const window_bytes r1 = full_window(st7789::panel_240x240, {1, false});
    const window_bytes r2 = full_window(st7789::panel_240x240, {2, false});
    const window_bytes r3 = full_window(st7789::panel_240x240, {3, false});
    EXPECT_EQ(r0.xs, 0); EXPECT_EQ(r0.ys, 0);
    EXPECT_EQ(r1.xs, 0); EXPECT_EQ(r1.ys, 0);
    EXPECT_EQ(r2.xs, 0); EXPECT_EQ(r2.ys, 80); EXPECT_EQ(r2.ye, 319);
    EXPECT_EQ(r3.xs, 80); EXPECT_EQ(r3.xe, 319); EXPECT_EQ(r3.ys, 0);  // MV: memory rows run along x
}

TEST(PanelGolden, MadctlPerRotation) {
    auto madctl = [](const panel_config& c, orientation o) {
        recorder rec;
        panel_driver<recording_bus> drv(rec.bus, c);
        EXPECT_EQ(drv.set_orientation(o), q3d::status::ok);
        EXPECT_EQ(rec.bus.size(), 2u);
        EXPECT_EQ(rec.bus.log()[0], recording_bus::c(0x36));
        return rec.bus.log()[1] & 0xFF;
    };
    EXPECT_EQ(madctl(st7789::panel_240x240, {0, false}), 0x00);
    EXPECT_EQ(madctl(st7789::panel_240x240, {1, false}), 0x60);
    EXPECT_EQ(madctl(st7789::panel_240x240, {2, false}), 0xC0);
    EXPECT_EQ(madctl(st7789::panel_240x240, {3, false}), 0xA0);
    EXPECT_EQ(madctl(st7789::panel_240x240, {0, true}), 0x40);   // mirror: MX flips
    EXPECT_EQ(madctl(st7789::panel_240x240, {1, true}), 0xE0);   // with MV the mirror is MY
    EXPECT_EQ(madctl(ili9341::panel_240x320, {0, false}), 0x48);
    EXPECT_EQ(madctl(ili9341::panel_240x320, {3, false}), 0xE8);
    EXPECT_EQ(madctl(st7735::panel_128x160, {0, false}), 0xC8);
    EXPECT_EQ(madctl(gc9a01::panel_240x240, {0, false}), 0x08);
}

TEST(PanelGolden, InitEssentials) {
    auto init_text = [](const panel_config& c) {
        recorder rec;
        panel_driver<recording_bus> drv(rec.bus, c);
        EXPECT_EQ(drv.init(), q3d::status::ok);
        return rec.text();
    };
    const std::string st = init_text(st7789::panel_240x240);
    EXPECT_EQ(st.rfind("reset low\ndelay 1 ms\nreset high\ndelay 120 ms\nC 01\ndelay 5 ms\n", 0), 0u) << st;
    EXPECT_NE(st.find("C 11\ndelay 120 ms\nC 3A 55\n"), std::string::npos);  // ST7789 wakes in 18 bpp
    EXPECT_NE(st.find("C 21\n"), std::string::npos);                        // IPS: INVON
    EXPECT_NE(st.find("C 29\n"), std::string::npos);
    const std::string gc = init_text(gc9a01::panel_240x240);
    EXPECT_NE(gc.find("C 01\ndelay 5 ms\nC FE\nC EF\n"), std::string::npos) << "GC9A01 needs 0xFE, 0xEF first";
    EXPECT_NE(init_text(ili9488::panel_320x480).find("C 3A 66\n"), std::string::npos);  // 18 bpp only
    EXPECT_NE(init_text(ili9341::panel_240x320).find("C 20\n"), std::string::npos);     // INVOFF
}

TEST(PanelGolden, WithoutResetLineSwresetWaits120ms) {
    recorder rec;
    rec.bus.set_has_reset(false);
    panel_driver<recording_bus> drv(rec.bus, st7789::panel_240x240);
    ASSERT_EQ(drv.init(), q3d::status::ok);
    EXPECT_EQ(rec.text().rfind("C 01\ndelay 120 ms\n", 0), 0u);
}

} // namespace
