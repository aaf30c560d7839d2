// The MCU HAL skeleton: function-pointer callbacks drive DC, CS and SPI in the right order.
#include <gtest/gtest.h>

#include <string>

#include "q3d/ports/driver.hpp"
#include "q3d/ports/mcu/hal_bus.hpp"
#include "q3d/ports/panels.hpp"

namespace {

using namespace q3d::ports;

struct fake_board {
    std::string trace;  // 'c'/'d' DC level, '[' ']' CS, 'w<n>' writes, 'r'/'R' reset, 'z<ms>' delays
    int fail_write = -1;
    int writes = 0;
};

bool spi_write(void* u, const std::uint8_t*, std::size_t n) {
    auto* b = static_cast<fake_board*>(u);
    b->trace += "w" + std::to_string(n);
    return b->writes++ != b->fail_write;
}
void set_dc(void* u, bool data) { static_cast<fake_board*>(u)->trace += data ? "d" : "c"; }
void set_cs(void* u, bool sel) { static_cast<fake_board*>(u)->trace += sel ? "[" : "]"; }
void set_reset(void* u, bool a) { static_cast<fake_board*>(u)->trace += a ? "R" : "r"; }
void delay(void* u, std::uint32_t ms) { static_cast<fake_board*>(u)->trace += "z" + std::to_string(ms); }

mcu_hal make_hal(fake_board& b, std::size_t max_chunk) {
    mcu_hal h;
    h.user = &b;
    h.spi_write = spi_write;
    h.set_dc = set_dc;
    h.set_cs = set_cs;
    h.set_reset = set_reset;
    h.delay_ms = delay;
    h.max_chunk = max_chunk;
    return h;
}

TEST(McuHal, CommandThenParametersWithDcAndCs) {
    fake_board b;
    hal_bus bus(make_hal(b, 0));
    const std::uint8_t p[4] = {0, 0, 0, 239};
    ASSERT_EQ(bus.command(0x2A, p, 4), q3d::status::ok);
    EXPECT_EQ(b.trace, "[cw1dw4]");
}

TEST(McuHal, PixelsAreSplitAtTheHalLimit) {
    fake_board b;
    hal_bus bus(make_hal(b, 100));
    std::uint8_t px[250] = {};
    ASSERT_EQ(bus.pixels(px, 250), q3d::status::ok);
    EXPECT_EQ(b.trace, "[dw100w100w50]");
}

TEST(McuHal, FailuresAndMissingLines) {
    fake_board b;
    b.fail_write = 1;
    hal_bus bus(make_hal(b, 0));
    const std::uint8_t p[1] = {0x55};
    EXPECT_EQ(bus.command(0x3A, p, 1), q3d::status::bus_error);
    EXPECT_EQ(bus.set_backlight(10), q3d::status::unsupported);
    EXPECT_EQ(bus.wait_te(5), q3d::status::unsupported);
    mcu_hal empty;
    hal_bus none(empty);
    EXPECT_EQ(none.command(0x29, nullptr, 0), q3d::status::bad_argument);
    EXPECT_EQ(none.pixels(p, 1), q3d::status::bad_argument);
}

TEST(McuHal, DriverInitThroughTheHal) {
    fake_board b;
    hal_bus bus(make_hal(b, 0));
    panel_driver<hal_bus> drv(bus, st7789::panel_240x240);
    ASSERT_EQ(drv.init(), q3d::status::ok);
    EXPECT_EQ(b.trace.rfind("Rz1rz120[cw1d]z5[cw1dw5]", 0), 0u) << b.trace;
}

} // namespace
