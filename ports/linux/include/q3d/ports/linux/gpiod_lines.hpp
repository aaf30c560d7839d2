// q3d/ports/linux/gpiod_lines.hpp - DC, RESET and backlight as GPIO outputs through libgpiod.
//
// The chip is found by label, not number (Raspberry Pi 5 moved the header GPIOs from gpiochip4 to
// gpiochip0 in kernel 6.6; older Pis: pinctrl-bcm2711 / pinctrl-bcm2835). Lines are requested as
// outputs under the consumer name "q3d"; close() releases them in reverse order, then the chip, and
// a failed open() leaves nothing open. Built against libgpiod 1.6 (Debian 12, Raspberry Pi OS bookworm)
// or 2.x (Debian 13), chosen at configure time (Q3D_GPIOD_MAJOR); tests/panel runs the line logic over
// recording doubles of both APIs and the real 2.x library. Errors name the gpio group (permissions),
// the consumer holding a busy line (and CE0/CE1), and the chips found when no label matches.
#pragma once
#include <cstdint>

#include "q3d/ports/bus.hpp"
#include "q3d/ports/linux/sys_io.hpp"

namespace q3d::ports::linux_io {

struct gpio_pins {
    const char* chip_labels = "pinctrl-rp1,pinctrl-bcm2711,pinctrl-bcm2835";  // first match wins
    const char* chip = nullptr;  // set: a path (/dev/gpiochip0), a name (gpiochip0) or labels instead
    int dc = 25;          // line offsets (= BCM GPIO numbers on a Pi); -1 = not wired
    int reset = 27;
    int backlight = 18;
    const char* consumer = "q3d";
};

class gpiod_lines {
public:
    gpiod_lines() = default;
    ~gpiod_lines() { close(); }
    gpiod_lines(const gpiod_lines&) = delete;
    gpiod_lines& operator=(const gpiod_lines&) = delete;

    [[nodiscard]] status open(const gpio_pins& pins);
    void close();
    // The table spidev_bus takes; valid while this object lives.
    [[nodiscard]] gpio_ops ops();
    [[nodiscard]] const char* error() const { return err_; }

private:
    static int set_value(void* self, line which, int value);
    status open_chip(const gpio_pins& pins);
    status request(int offset, const char* role, int slot);

    void* chip_ = nullptr;      // gpiod_chip*
    void* handles_[3] = {};     // 1.6: gpiod_line*; 2.x: gpiod_line_request*
    int offsets_[3] = {-1, -1, -1};
    const char* consumer_ = "q3d";
    char err_[256] = {};
};

} // namespace q3d::ports::linux_io
