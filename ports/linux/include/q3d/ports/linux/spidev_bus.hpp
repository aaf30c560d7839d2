// q3d/ports/linux/spidev_bus.hpp - the bus contract over Linux spidev, with DC / RESET / backlight on
// GPIO lines (gpiod_lines.hpp, or any gpio_ops).
//
//     q3d::ports::linux_io::gpiod_lines gpio;            // DC 25, RESET 27, backlight 18 by default
//     if (gpio.open({}) != q3d::status::ok) { fprintf(stderr, "%s\n", gpio.error()); ... }
//     q3d::ports::linux_io::spidev_bus bus(q3d::ports::linux_io::real_sys(), gpio.ops());
//     if (bus.open({}) != q3d::status::ok) { fprintf(stderr, "%s\n", bus.error()); ... }
//     q3d::ports::panel_driver<q3d::ports::linux_io::spidev_bus> panel(bus, q3d::ports::st7789::panel_240x240);
//
// Commands and their parameters go at command_hz (<= 10 MHz by default, as Linux's panel-mipi-dbi
// does: init registers are not specified for full speed), pixels at pixel_hz. Pixel streams are cut
// by transfer_plan.hpp (bufsiz, DMA alignment, < 512 transfers per message) and sent straight from the
// caller's memory: nothing is copied, nothing allocated. Chip select is the kernel's (CE0/CE1).
// Errors: the status plus a one-line explanation in error() (permissions name the spi/gpio group).
#pragma once
#include <cstddef>
#include <cstdint>
#include <linux/spi/spidev.h>

#include "q3d/ports/bus.hpp"
#include "q3d/ports/linux/sys_io.hpp"
#include "q3d/ports/linux/transfer_plan.hpp"

namespace q3d::ports::linux_io {

inline constexpr const char* bufsiz_path = "/sys/module/spidev/parameters/bufsiz";

struct spidev_config {
    const char* device = "/dev/spidev0.0";
    std::uint32_t pixel_hz = 62'500'000;
    std::uint32_t command_hz = 10'000'000;
    std::uint8_t mode = 0;            // SPI mode 0 (most panels; some ST7789 modules without CS want 3)
    std::size_t max_transfer = 0;     // optional per-transfer limit, 0 = none
};

class spidev_bus {
public:
    static constexpr std::size_t transfer_slots = 64;  // spi_ioc_transfer entries kept in the object

    spidev_bus(const sys_ops& sys, const gpio_ops& gpio) : sys_(sys), gpio_(gpio) {}
    ~spidev_bus() { close(); }
    spidev_bus(const spidev_bus&) = delete;
    spidev_bus& operator=(const spidev_bus&) = delete;

    // Read bufsiz, open the device, set mode, 8 bits per word and the pixel clock.
    [[nodiscard]] status open(const spidev_config& cfg);
    void close();

    [[nodiscard]] status command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n);
    [[nodiscard]] status pixels(const std::uint8_t* bytes, std::size_t n);
    [[nodiscard]] status set_reset(bool asserted);
    [[nodiscard]] status set_backlight(std::uint8_t level);
    void delay_ms(std::uint32_t ms);

    [[nodiscard]] const char* error() const { return err_; }
    [[nodiscard]] std::size_t bufsiz() const { return limits_.bufsiz; }
    [[nodiscard]] const transfer_limits& limits() const { return limits_; }
    [[nodiscard]] std::uint32_t messages_sent() const { return messages_; }

private:
    status stream(const std::uint8_t* bytes, std::size_t n, std::uint32_t hz);
    status set_line(line which, int value, const char* role);
    const char* not_a_device(const char* path) const;

    sys_ops sys_;
    gpio_ops gpio_;
    spidev_config cfg_{};
    transfer_limits limits_{};
    int fd_ = -1;
    int dc_level_ = -1;  // last DC level set, -1 unknown
    std::uint32_t messages_ = 0;
    spi_ioc_transfer xfers_[transfer_slots] = {};
    char err_[256] = {};
};

static_assert(is_bus_v<spidev_bus>);

} // namespace q3d::ports::linux_io
