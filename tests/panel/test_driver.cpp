// The driver over the recording mock: contract checks, byte counting, format conversion, errors.
#include <gtest/gtest.h>

#include "panel_log.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/driver.hpp"
#include "q3d/ports/panels.hpp"

namespace q3d::ports {
int header_check_panels();
}

namespace {

using namespace q3d::ports;
using q3d::rect;
using q3d::status;
using q3d::test::recorder;

static_assert(is_bus_v<recording_bus>);
static_assert(is_bus_v<bus_interface>);
static_assert(!is_bus_v<int>);
static_assert(has_wait_te_v<bus_interface>);
static_assert(!has_wait_te_v<recording_bus>);

TEST(PanelDriver, EveryBuiltinPanelIsValidAndFindable) {
    EXPECT_EQ(header_check_panels(), 10);
    for (const panel_config* c : builtin_panels) {
        EXPECT_TRUE(panel_config_valid(*c)) << c->controller << " " << c->variant;
        EXPECT_EQ(find_panel(c->controller, c->width, c->height), c);
        EXPECT_EQ(find_panel(c->controller, c->height, c->width), c);  // either orientation
    }
    EXPECT_EQ(find_panel("ST7789"), &st7789::panel_240x240);
    EXPECT_EQ(find_panel("st7735", 160, 80), &st7735::panel_80x160);
    EXPECT_EQ(find_panel("st7789", 100, 100), nullptr);
    EXPECT_EQ(find_panel("ssd1351"), nullptr);
    EXPECT_EQ(find_panel(nullptr), nullptr);
}

TEST(PanelDriver, WindowCostsElevenBytesAndIsCounted) {
    recorder rec;
    panel_driver<recording_bus> drv(rec.bus, st7789::panel_240x240);
    ASSERT_EQ(drv.set_orientation({}), status::ok);
    drv.reset_stats();
    rec.bus.clear();
    ASSERT_EQ(drv.set_window({10, 20, 30, 40}), status::ok);
    EXPECT_EQ(drv.stats().total(), 11u);
    EXPECT_EQ(drv.stats().windows, 1u);
    EXPECT_EQ(rec.text(), "C 2A 00 0A 00 1D\nC 2B 00 14 00 27\nC 2C\n");
    const std::uint8_t px[6] = {1, 2, 3, 4, 5, 6};
    ASSERT_EQ(drv.write_bytes(px, 6), status::ok);
    EXPECT_EQ(drv.stats().pixel_bytes, 6u);
    EXPECT_EQ(drv.stats().total(), rec.bus.size());  // every recorded byte was counted
}

TEST(PanelDriver, RejectsBadWindowsAndOrientations) {
    recorder rec;
    panel_driver<recording_bus> drv(rec.bus, st7789::panel_135x240);
    ASSERT_EQ(drv.set_orientation({1, false}), status::ok);
    EXPECT_EQ(drv.width(), 240);
    EXPECT_EQ(drv.height(), 135);
    const std::size_t before = rec.bus.size();
    EXPECT_EQ(drv.set_window({0, 0, 241, 10}), status::bad_argument);
    EXPECT_EQ(drv.set_window({-1, 0, 10, 10}), status::bad_argument);
    EXPECT_EQ(drv.set_window({5, 5, 5, 10}), status::bad_argument);
    EXPECT_EQ(drv.set_window({0, 0, 10, 136}), status::bad_argument);
    EXPECT_EQ(drv.set_orientation({4, false}), status::bad_argument);
    EXPECT_EQ(drv.init({7, false}), status::bad_argument);
    EXPECT_EQ(rec.bus.size(), before) << "nothing sent for rejected calls";
    EXPECT_EQ(drv.write_pixels(static_cast<const q3d::rgb565*>(nullptr), 3), status::bad_argument);
}

TEST(PanelDriver, ConvertsFormatsToTheWire) {
    recorder rec;
    panel_driver<recording_bus> d16(rec.bus, st7789::panel_240x240);
    const q3d::rgb565 native[1] = {{0xF81F}};
    const q3d::rgb888 full[1] = {{0xFF, 0x80, 0x07}};
    const q3d::rgb565_be be[1] = {q3d::rgb565_be::from_rgb8(0x12, 0x34, 0x56)};
    ASSERT_EQ(d16.write_pixels(native, 1), status::ok);
    ASSERT_EQ(d16.write_pixels(full, 1), status::ok);
    ASSERT_EQ(d16.write_pixels(be, 1), status::ok);
    const std::uint16_t v888 = q3d::rgb565::from_rgb8(0xFF, 0x80, 0x07).v;
    const std::uint16_t vbe = q3d::rgb565::from_rgb8(0x12, 0x34, 0x56).v;
    const std::uint16_t want[] = {0xF8, 0x1F, std::uint16_t(v888 >> 8), std::uint16_t(v888 & 0xFF),
                                  std::uint16_t(vbe >> 8), std::uint16_t(vbe & 0xFF)};
    ASSERT_EQ(rec.bus.size(), 6u);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(rec.bus.log()[i], want[i]) << i;

    recorder rec3;
    panel_driver<recording_bus> d18(rec3.bus, ili9488::panel_320x480);
    ASSERT_EQ(d18.write_pixels(native, 1), status::ok);  // 565 -> 666: exact expansion, top 6 bits
    const q3d::rgb8 c = native[0].to_rgb8();
    ASSERT_EQ(rec3.bus.size(), 3u);
    EXPECT_EQ(rec3.bus.log()[0], c.r & 0xFC);
    EXPECT_EQ(rec3.bus.log()[1], c.g & 0xFC);
    EXPECT_EQ(rec3.bus.log()[2], c.b & 0xFC);
}

TEST(PanelDriver, LongConversionsAreChunkedAndComplete) {
    recorder rec;
    panel_driver<recording_bus> drv(rec.bus, ili9488::panel_320x480);
    std::vector<q3d::rgb888> px(1000);
    for (std::size_t i = 0; i < px.size(); ++i) px[i] = {std::uint8_t(i), std::uint8_t(i * 3), std::uint8_t(i * 7)};
    ASSERT_EQ(drv.write_pixels(px.data(), px.size()), status::ok);
    ASSERT_EQ(rec.bus.size(), 3000u);
    for (std::size_t i = 0; i < px.size(); ++i) EXPECT_EQ(rec.bus.log()[3 * i + 2], px[i].b & 0xFC);
}

TEST(PanelDriver, BusErrorsPropagateFromEveryStepOfInit) {
    // Count the calls a clean init makes, then fail each one in turn.
    for (std::size_t n = 0; n < 80; ++n) {
        recorder rec;
        rec.bus.fail_after(n);
        panel_driver<recording_bus> drv(rec.bus, gc9a01::panel_240x240);
        const status s = drv.init();
        if (s == status::ok) break;
        EXPECT_EQ(s, status::bus_error) << n;
    }
}

TEST(PanelDriver, FullLogIsReportedNotTruncatedSilently) {
    std::uint16_t tiny[8];
    recording_bus bus(tiny, 8);
    panel_driver<recording_bus> drv(bus, st7789::panel_240x240);
    EXPECT_EQ(drv.init(), status::buffer_too_small);
    EXPECT_TRUE(bus.overflowed());
}

TEST(PanelDriver, BandSinkStreamsBandsAtTheirRows) {
    recorder rec;
    panel_driver<recording_bus> drv(rec.bus, st7789::panel_240x240);
    ASSERT_EQ(drv.set_orientation({}), status::ok);
    rec.bus.clear();
    std::vector<q3d::rgb565_be> band(240 * 16, q3d::rgb565_be::from_rgb8(255, 0, 0));
    band_sink<recording_bus> sink(drv);
    q3d::framebuffer<q3d::rgb565_be> fb(band.data(), 240, 16, 240, 32);
    EXPECT_EQ(sink(fb), status::ok);
    EXPECT_EQ(rec.text().rfind("C 2A 00 00 00 EF\nC 2B 00 20 00 EF\nC 2C [7680 bytes", 0), 0u) << rec.text();
    // The next band continues the same RAMWR: no second window.
    q3d::framebuffer<q3d::rgb565_be> next(band.data(), 240, 16, 240, 48);
    rec.bus.clear();
    EXPECT_EQ(sink(next), status::ok);
    EXPECT_EQ(rec.bus.size(), 7680u);
    // A band elsewhere opens a new window.
    q3d::framebuffer<q3d::rgb565_be> again(band.data(), 240, 16, 240, 0);
    rec.bus.clear();
    EXPECT_EQ(sink(again), status::ok);
    EXPECT_EQ(rec.bus.size(), 7680u + 11u);
    q3d::framebuffer<q3d::rgb565_be> narrow(band.data(), 200, 16, 240, 0);
    EXPECT_EQ(sink(narrow), status::bad_argument);  // not as wide as the glass
    EXPECT_EQ(sink.result(), status::bad_argument);
}

TEST(PanelDriver, AdapterRunsTheDriverThroughTheAbstractClass) {
    recorder a, b;
    bus_adapter<recording_bus> adapted(b.bus);
    bus_interface& any = adapted;
    panel_driver<recording_bus> direct(a.bus, st7735::panel_80x160);
    panel_driver<bus_interface> dynamic(any, st7735::panel_80x160);
    ASSERT_EQ(direct.init({3, true}), status::ok);
    ASSERT_EQ(dynamic.init({3, true}), status::ok);
    EXPECT_EQ(a.text(), b.text());
    EXPECT_EQ(dynamic.wait_te(10), status::unsupported);
}

TEST(PanelDriver, SleepDisplayTearingAndBacklightCommands) {
    recorder rec;
    panel_driver<recording_bus> drv(rec.bus, st7789::panel_240x240);
    ASSERT_EQ(drv.sleep(true), status::ok);
    EXPECT_TRUE(drv.sleeping());
    ASSERT_EQ(drv.sleep(false), status::ok);
    ASSERT_EQ(drv.display_on(false), status::ok);
    ASSERT_EQ(drv.set_tearing_effect(true), status::ok);
    ASSERT_EQ(drv.set_tearing_effect(false), status::ok);
    ASSERT_EQ(drv.set_backlight(128), status::ok);
    EXPECT_EQ(rec.text(), "C 10\ndelay 120 ms\nC 11\ndelay 120 ms\nC 28\nC 35 00\nC 34\nbacklight 128\n");
}

} // namespace
