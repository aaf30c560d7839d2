// The GPIO line logic (gpiod_lines.cpp) over a recording double of libgpiod: built twice, against the
// 1.6 API (q3d_panel_gpio_v1) and the 2.x API (q3d_panel_gpio_v2), with the same expectations: chip by
// label, name or path; outputs requested high under "q3d"; values; the reset pulse; release in reverse
// order; every error path names the line or chip and the fix, and leaves nothing open.
#include <gtest/gtest.h>

#include <cerrno>
#include <string>

#include "fake_gpiod.hpp"
#include "q3d/ports/driver.hpp"
#include "q3d/ports/linux/gpiod_lines.hpp"
#include "q3d/ports/linux/spidev_bus.hpp"
#include "q3d/ports/panels.hpp"

namespace {

using namespace q3d::ports::linux_io;
using q3d::status;
using q3d::test::fake_gpiod;

class GpioLines : public ::testing::Test {
protected:
    void SetUp() override {
        fake_gpiod().reset();
        fake_gpiod().chips = {{"/dev/gpiochip0", "raspberrypi-exp-gpio", 8}, {"/dev/gpiochip1", "pinctrl-bcm2711", 58}};
    }
    void TearDown() override {
        EXPECT_EQ(fake_gpiod().lines_held, 0) << "every line released";
        EXPECT_EQ(fake_gpiod().chips_open, 0) << "every chip closed";
    }
    static bool has(const std::string& text, const char* what) { return text.find(what) != std::string::npos; }
};

TEST_F(GpioLines, FindsTheChipByLabelAndRequestsOutputsHigh) {
    {
        gpiod_lines g;
        ASSERT_EQ(g.open({}), status::ok) << g.error();
        EXPECT_EQ(fake_gpiod().lines_held, 3);
    }
    EXPECT_EQ(fake_gpiod().joined(),
              "open /dev/gpiochip0\nclose /dev/gpiochip0\nopen /dev/gpiochip1\n"
              "request 25 out 1 q3d\nrequest 27 out 1 q3d\nrequest 18 out 1 q3d\n"
              "release 18\nrelease 27\nrelease 25\nclose /dev/gpiochip1\n")
        << "API " << fake_gpiod().api;
}

TEST_F(GpioLines, ChipByNameOrPath) {
    for (const char* spec : {"gpiochip1", "/dev/gpiochip1", "pinctrl-bcm2711"}) {
        fake_gpiod().trace.clear();
        gpiod_lines g;
        gpio_pins pins;
        pins.chip = spec;
        pins.reset = pins.backlight = -1;
        ASSERT_EQ(g.open(pins), status::ok) << spec << ": " << g.error();
        EXPECT_EQ(fake_gpiod().trace.back(), "request 25 out 1 q3d") << spec;
    }
}

TEST_F(GpioLines, ValuesAndTheResetPulseThroughTheDriver) {
    gpiod_lines g;
    ASSERT_EQ(g.open({}), status::ok) << g.error();
    // A kernel that accepts everything: only the GPIO side is looked at here.
    sys_ops sys;
    sys.open = [](void*, const char*, int) { return 3; };
    sys.close = [](void*, int) { return 0; };
    sys.ioctl = [](void*, int, unsigned long, void*) { return 0; };
    sys.read_text = [](void*, const char*, char*, std::size_t) -> long { return -ENOENT; };
    spidev_bus bus(sys, g.ops());
    ASSERT_EQ(bus.open({}), status::ok) << bus.error();
    fake_gpiod().trace.clear();
    q3d::ports::panel_driver<spidev_bus> drv(bus, q3d::ports::st7789::panel_240x240);
    ASSERT_EQ(drv.init(), status::ok) << bus.error();
    ASSERT_EQ(drv.set_backlight(0), status::ok);
    const std::string t = fake_gpiod().joined();
    EXPECT_EQ(t.rfind("set 27 0\nset 27 1\nset 25 0\n", 0), 0u) << t;  // reset low, high, then the first command
    EXPECT_TRUE(has(t, "set 25 1\n")) << t;
    EXPECT_EQ(fake_gpiod().trace.back(), "set 18 0");
}

TEST_F(GpioLines, LinesNotWiredAreNotRequested) {
    gpiod_lines g;
    gpio_pins pins;
    pins.reset = -1;
    pins.backlight = -1;
    ASSERT_EQ(g.open(pins), status::ok);
    EXPECT_EQ(fake_gpiod().lines_held, 1);
    const gpio_ops ops = g.ops();
    EXPECT_EQ(ops.set(ops.user, line::reset, 0), -ENOENT);
    EXPECT_EQ(ops.set(ops.user, line::dc, 1), 0);
}

TEST_F(GpioLines, ABusyLineNamesItsHolderAndNothingStaysOpen) {
    fake_gpiod().held[27] = "other-display";
    gpiod_lines g;
    EXPECT_EQ(g.open({}), status::bus_error);
    const std::string e = g.error();
    EXPECT_TRUE(has(e, "GPIO 27 (RESET) is busy")) << e;
    EXPECT_TRUE(has(e, "held by 'other-display'")) << e;
    EXPECT_TRUE(has(fake_gpiod().joined(), "release 25\nclose /dev/gpiochip1\n")) << fake_gpiod().joined();
}

TEST_F(GpioLines, ChipSelectPinsPointAtCe0AndCe1) {
    fake_gpiod().held[8] = "spi0 CS0";
    gpiod_lines g;
    gpio_pins pins;
    pins.dc = 8;
    EXPECT_EQ(g.open(pins), status::bus_error);
    EXPECT_TRUE(has(g.error(), "held by 'spi0 CS0'")) << g.error();
    EXPECT_TRUE(has(g.error(), "CE0 (GPIO 8)")) << g.error();
}

TEST_F(GpioLines, NoMatchingLabelListsTheChipsFound) {
    gpiod_lines g;
    gpio_pins pins;
    pins.chip_labels = "pinctrl-rp1";
    EXPECT_EQ(g.open(pins), status::bus_error);
    const std::string e = g.error();
    EXPECT_TRUE(has(e, "no gpiochip labelled pinctrl-rp1")) << e;
    EXPECT_TRUE(has(e, "gpiochip0 (raspberrypi-exp-gpio), gpiochip1 (pinctrl-bcm2711)")) << e;
    EXPECT_TRUE(has(e, "--chip")) << e;
}

TEST_F(GpioLines, NoChipsAtAllSaysSo) {
    fake_gpiod().chips.clear();
    gpiod_lines g;
    EXPECT_EQ(g.open({}), status::bus_error);
    EXPECT_TRUE(has(g.error(), "no /dev/gpiochip*")) << g.error();
    gpio_pins pins;
    pins.chip = "/dev/gpiochip4";
    EXPECT_EQ(g.open(pins), status::bus_error);
    EXPECT_TRUE(has(g.error(), "/dev/gpiochip4 does not exist")) << g.error();
}

TEST_F(GpioLines, PermissionDeniedNamesTheGpioGroup) {
    fake_gpiod().open_errno = EACCES;
    gpiod_lines g;
    EXPECT_EQ(g.open({}), status::bus_error);
    EXPECT_TRUE(has(g.error(), "'gpio' group")) << g.error();
    EXPECT_TRUE(has(g.error(), "usermod -aG gpio")) << g.error();
}

TEST_F(GpioLines, ALineOffTheChipIsNamed) {
    gpiod_lines g;
    gpio_pins pins;
    pins.backlight = 99;
    EXPECT_EQ(g.open(pins), status::bus_error);
    EXPECT_TRUE(has(g.error(), "GPIO 99 (backlight)")) << g.error();
}

TEST_F(GpioLines, AFailingSetReturnsTheErrno) {
    gpiod_lines g;
    ASSERT_EQ(g.open({}), status::ok);
    fake_gpiod().set_errno = EIO;
    const gpio_ops ops = g.ops();
    EXPECT_EQ(ops.set(ops.user, line::dc, 0), -EIO);
}

TEST_F(GpioLines, CloseTwiceAndReopenAreSafe) {
    gpiod_lines g;
    ASSERT_EQ(g.open({}), status::ok);
    ASSERT_EQ(g.open({}), status::ok);  // reopening closes first
    g.close();
    g.close();
    EXPECT_EQ(fake_gpiod().lines_held, 0);
}

} // namespace
