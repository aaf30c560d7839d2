// The virtual panel: hand-made byte streams with each protocol violation are reported; the model's
// addressing (MADCTL, window wrap-around, offsets), colour order and inversion behave as specified.
#include <gtest/gtest.h>

#include <vector>

#include "panel/panel_bus.hpp"
#include "panel/virtual_panel.hpp"
#include "q3d/ports/driver.hpp"
#include "q3d/ports/mock/recording_bus.hpp"
#include "q3d/ports/panels.hpp"

namespace {

using q3d::ports::recording_bus;
using namespace q3d::sim;

// A hand-made stream in recording_bus encoding.
struct stream {
    std::vector<std::uint16_t> v;
    stream& cmd(std::uint8_t c, std::initializer_list<std::uint8_t> params = {}) {
        v.push_back(recording_bus::c(c));
        for (std::uint8_t p : params) v.push_back(p);
        return *this;
    }
    stream& data(std::initializer_list<std::uint8_t> bytes) {
        for (std::uint8_t p : bytes) v.push_back(p);
        return *this;
    }
    stream& wait(std::uint16_t ms) {
        v.push_back(recording_bus::ms(ms));
        return *this;
    }
    stream& reset(bool asserted) {
        v.push_back(static_cast<std::uint16_t>(0x2000 | (asserted ? 1 : 0)));
        return *this;
    }
    // A correct wake-up: SWRESET, SLPOUT, 16 bpp, DISPON.
    stream& wake() {
        return cmd(0x01).wait(120).cmd(0x11).wait(120).cmd(0x3A, {0x55}).cmd(0x29);
    }
    stream& window(int xs, int xe, int ys, int ye) {
        auto hi = [](int x) { return std::uint8_t(x >> 8); };
        auto lo = [](int x) { return std::uint8_t(x & 0xFF); };
        return cmd(0x2A, {hi(xs), lo(xs), hi(xe), lo(xe)}).cmd(0x2B, {hi(ys), lo(ys), hi(ye), lo(ye)});
    }
};

const panel_model& st7789() { return *find_panel_model("st7789", 240, 240); }

std::vector<panel_fault> faults_of(const panel_model& m, const stream& s) {
    virtual_panel p(m);
    replay(p, s.v.data(), s.v.size());
    std::vector<panel_fault> out;
    for (const panel_error& e : p.errors()) out.push_back(e.kind);
    return out;
}

bool only(const std::vector<panel_fault>& got, panel_fault f) {
    return !got.empty() && std::all_of(got.begin(), got.end(), [&](panel_fault g) { return g == f; });
}

TEST(VirtualPanel, CleanStreamHasNoErrors) {
    stream s;
    s.wake().window(0, 1, 0, 0).cmd(0x2C).data({0xF8, 0x00, 0x07, 0xE0});
    EXPECT_TRUE(faults_of(st7789(), s).empty());
}

TEST(VirtualPanel, PixelDataBeforeTheWindowIsSet) {
    stream s;
    s.wake().cmd(0x2A, {0, 0, 0, 1}).cmd(0x2C).data({1, 2});
    EXPECT_TRUE(only(faults_of(st7789(), s), panel_fault::pixel_before_window));
}

TEST(VirtualPanel, WritesBeforeSleepOut) {
    stream s;
    s.cmd(0x01).wait(120).cmd(0x3A, {0x55}).cmd(0x29).window(0, 0, 0, 0).cmd(0x2C).data({1, 2});
    EXPECT_TRUE(only(faults_of(st7789(), s), panel_fault::write_before_sleep_out));
}

TEST(VirtualPanel, WritesWhileTheDisplayIsOff) {
    stream s;
    s.cmd(0x01).wait(120).cmd(0x11).wait(120).cmd(0x3A, {0x55}).window(0, 0, 0, 0).cmd(0x2C).data({1, 2});
    EXPECT_TRUE(only(faults_of(st7789(), s), panel_fault::write_while_display_off));
}

TEST(VirtualPanel, WrongParameterCounts) {
    stream a, b, c;
    a.wake().cmd(0x2A, {0, 0, 0});           // CASET takes 4
    b.wake().cmd(0x36, {0x00, 0x00});         // MADCTL takes 1
    c.wake().cmd(0x29, {0x01});               // DISPON takes none
    EXPECT_TRUE(only(faults_of(st7789(), a), panel_fault::bad_param_count));
    EXPECT_TRUE(only(faults_of(st7789(), b), panel_fault::bad_param_count));
    EXPECT_TRUE(only(faults_of(st7789(), c), panel_fault::bad_param_count));
}

TEST(VirtualPanel, PixelDataNotAMultipleOfThePixelSize) {
    stream a, b;
    a.wake().window(0, 9, 0, 0).cmd(0x2C).data({1, 2, 3, 4, 5});  // 16 bpp: 2.5 pixels
    b.cmd(0x01).wait(120).cmd(0x11).wait(120).cmd(0x29).window(0, 9, 0, 0).cmd(0x2C).data({1, 2, 3, 4});
    EXPECT_TRUE(only(faults_of(st7789(), a), panel_fault::bad_pixel_length));
    // Without COLMOD the ST7789 is still in its power-up 18 bpp: 4 bytes are not whole pixels either.
    EXPECT_TRUE(only(faults_of(st7789(), b), panel_fault::bad_pixel_length));
}

TEST(VirtualPanel, UnknownCommandAndOrphanData) {
    stream a, b;
    a.wake().cmd(0x5A);
    b.data({0x00});
    EXPECT_TRUE(only(faults_of(st7789(), a), panel_fault::unknown_command));
    EXPECT_TRUE(only(faults_of(st7789(), b), panel_fault::data_without_command));
}

TEST(VirtualPanel, CommandsInsideSettleTimes) {
    stream a, b, c;
    a.cmd(0x01).cmd(0x11);                         // nothing for 5 ms after SWRESET
    b.cmd(0x01).wait(5).cmd(0x11).cmd(0x29);       // nor after SLPOUT
    c.reset(true).wait(1).reset(false).wait(10).cmd(0x01);  // 120 ms after a hardware reset
    EXPECT_TRUE(only(faults_of(st7789(), a), panel_fault::too_soon));
    EXPECT_TRUE(only(faults_of(st7789(), b), panel_fault::too_soon));
    EXPECT_TRUE(only(faults_of(st7789(), c), panel_fault::too_soon));
}

TEST(VirtualPanel, WindowOutOfRange) {
    stream s;
    s.wake().window(0, 240, 0, 0).cmd(0x2C).data({1, 2});  // columns end at 239 with MV = 0
    EXPECT_TRUE(only(faults_of(st7789(), s), panel_fault::window_out_of_range));
    stream t;
    t.wake().cmd(0x36, {0x20}).window(0, 319, 0, 0).cmd(0x2C).data({1, 2});  // with MV they reach 319
    EXPECT_TRUE(faults_of(st7789(), t).empty());
}

TEST(VirtualPanel, Ili9488Refuses16BitsOverSpi) {
    stream s;
    s.wake();
    EXPECT_TRUE(only(faults_of(*find_panel_model("ili9488"), s), panel_fault::unsupported_colmod));
}

TEST(VirtualPanel, Gc9a01VendorRegistersNeedUnlock) {
    stream a, b;
    a.cmd(0x01).wait(120).cmd(0xEB, {0x14});
    b.cmd(0x01).wait(120).cmd(0xFE).cmd(0xEF).cmd(0xEB, {0x14});
    EXPECT_TRUE(only(faults_of(*find_panel_model("gc9a01"), a), panel_fault::locked_register));
    EXPECT_TRUE(faults_of(*find_panel_model("gc9a01"), b).empty());
}

TEST(VirtualPanel, BytesWhileResetIsLow) {
    stream s;
    s.reset(true).cmd(0x29);
    EXPECT_TRUE(only(faults_of(st7789(), s), panel_fault::bytes_during_reset));
}

TEST(VirtualPanel, WindowWrapsAroundRowByRowAndBackToTheTop) {
    stream s;
    s.wake().cmd(0x21).window(10, 11, 20, 21).cmd(0x2C);
    // five pixels into a 2x2 window: the fifth wraps to the top-left again
    s.data({0xF8, 0x00, 0x07, 0xE0, 0x00, 0x1F, 0xFF, 0xFF, 0x00, 0x00});
    virtual_panel p(st7789());
    replay(p, s.v.data(), s.v.size());
    ASSERT_TRUE(p.errors().empty()) << p.error_report();
    const image_rgb g = p.glass();
    EXPECT_EQ(g.at(10, 20), (q3d::rgb8{0, 0, 0}));  // overwritten by the fifth pixel
    EXPECT_EQ(g.at(11, 20), (q3d::rgb8{0, 255, 0}));
    EXPECT_EQ(g.at(10, 21), (q3d::rgb8{0, 0, 255}));
    EXPECT_EQ(g.at(11, 21), (q3d::rgb8{255, 255, 255}));
}

TEST(VirtualPanel, MadctlAddressingAndColourPhysics) {
    // MV|MX on the 240x240 ST7789: logical (x, y) lands at memory row x, column 239 - y.
    stream s;
    s.wake().cmd(0x21).cmd(0x36, {0x60}).window(5, 5, 7, 7).cmd(0x2C).data({0xF8, 0x00});
    virtual_panel p(st7789());
    replay(p, s.v.data(), s.v.size());
    EXPECT_EQ(p.memory().at(239 - 7, 5), (q3d::rgb8{255, 0, 0}));
    EXPECT_EQ(p.glass().at(239 - 7, 5), (q3d::rgb8{255, 0, 0}));
    // Without INVON the IPS glass inverts; with BGR set on an RGB glass red shows blue.
    stream t;
    t.wake().cmd(0x36, {0x08}).window(0, 0, 0, 0).cmd(0x2C).data({0xF8, 0x00});
    virtual_panel q(st7789());
    replay(q, t.v.data(), t.v.size());
    EXPECT_EQ(q.glass().at(0, 0), (q3d::rgb8{255, 255, 0}));  // red -> blue (BGR) -> inverted: yellow
}

TEST(VirtualPanel, GlassIsBlackWhileAsleepOrOff) {
    stream s;
    s.wake().cmd(0x21).window(0, 0, 0, 0).cmd(0x2C).data({0xFF, 0xFF}).cmd(0x28);
    virtual_panel p(st7789());
    replay(p, s.v.data(), s.v.size());
    EXPECT_EQ(p.glass().at(0, 0), (q3d::rgb8{0, 0, 0}));
    EXPECT_FALSE(p.display_on());
}

TEST(VirtualPanel, DriverInitIsCleanOnEveryModel) {
    for (const q3d::ports::panel_config* c : q3d::ports::builtin_panels) {
        const panel_model* m = find_panel_model(c->controller, c->width, c->height);
        ASSERT_NE(m, nullptr) << c->controller << " " << c->variant;
        virtual_panel p(*m);
        panel_bus bus(p);
        q3d::ports::panel_driver<panel_bus> drv(bus, *c);
        for (std::uint8_t r = 0; r < 4; ++r) {
            ASSERT_EQ(drv.init({r, false}), q3d::status::ok);
            ASSERT_EQ(drv.fill_rect(q3d::rect{0, 0, drv.width(), drv.height()}, q3d::rgb565{0}), q3d::status::ok);
        }
        p.end_of_stream();
        EXPECT_TRUE(p.errors().empty()) << c->controller << " " << c->variant << ":\n" << p.error_report();
    }
}

} // namespace
