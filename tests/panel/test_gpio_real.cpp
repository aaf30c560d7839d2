// gpiod_lines over the real libgpiod (1.6 from Debian in q3d_panel_linux; the 2.2.4 test library in
// q3d_panel_gpio_real2): without a Raspberry Pi the error paths run through the library itself.
#include <gtest/gtest.h>

#include <string>
#include <sys/stat.h>

#include "q3d/ports/linux/gpiod_lines.hpp"

namespace {

using namespace q3d::ports::linux_io;
using q3d::status;

bool has(const std::string& text, const char* what) { return text.find(what) != std::string::npos; }

TEST(GpioReal, AMissingChipPathIsNamed) {
    gpiod_lines g;
    gpio_pins pins;
    pins.chip = "/dev/gpiochip-q3d-test-none";
    EXPECT_EQ(g.open(pins), status::bus_error);
    EXPECT_TRUE(has(g.error(), "/dev/gpiochip-q3d-test-none does not exist")) << g.error();
}

TEST(GpioReal, ANonChipDeviceIsRefused) {
    gpiod_lines g;
    gpio_pins pins;
    pins.chip = "/dev/null";
    EXPECT_EQ(g.open(pins), status::bus_error);
    EXPECT_TRUE(has(g.error(), "cannot open /dev/null")) << g.error();
}

TEST(GpioReal, LabelsNotFoundOnThisMachine) {
    gpiod_lines g;
    gpio_pins pins;
    pins.chip_labels = "q3d-no-such-label";
    EXPECT_EQ(g.open(pins), status::bus_error);
    struct stat st {};
    if (::stat("/dev/gpiochip0", &st) == 0)
        EXPECT_TRUE(has(g.error(), "found gpiochip0 (")) << g.error();
    else
        EXPECT_TRUE(has(g.error(), "no /dev/gpiochip*")) << g.error();
}

} // namespace
