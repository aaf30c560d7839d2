// q3d/ports/mcu/hal_bus.hpp - the bus contract over a microcontroller's SPI and GPIO, through a table of
// plain function pointers the firmware fills in (so it works with any vendor HAL, C or C++).
//
// Sketch for a board (names of your HAL will differ):
//
//     static bool spi_write(void*, const uint8_t* p, size_t n) { return HAL_SPI_Transmit(&hspi1, p, n, 100) == HAL_OK; }
//     static void dc(void*, bool data) { HAL_GPIO_WritePin(DC_GPIO_Port, DC_Pin, data ? GPIO_PIN_SET : GPIO_PIN_RESET); }
//     static void cs(void*, bool sel) { HAL_GPIO_WritePin(CS_GPIO_Port, CS_Pin, sel ? GPIO_PIN_RESET : GPIO_PIN_SET); }
//     static void rst(void*, bool asserted) { HAL_GPIO_WritePin(RST_GPIO_Port, RST_Pin, asserted ? GPIO_PIN_RESET : GPIO_PIN_SET); }
//     static void wait(void*, uint32_t ms) { HAL_Delay(ms); }
//     const q3d::ports::mcu_hal hal{nullptr, spi_write, dc, cs, rst, nullptr, wait, nullptr, 65535};
//     q3d::ports::hal_bus bus(hal);
//     q3d::ports::panel_driver<q3d::ports::hal_bus> panel(bus, q3d::ports::st7789::panel_240x240);
//
// `spi_write` must block until the bytes are out (or return after queueing DMA and make the next call
// wait: DC must not change while bytes are still shifting). `max_chunk` is the longest single write the
// HAL takes (a DMA counter limit, 65535 on many parts); 0 means no limit. `set_cs`, `set_reset`,
// `set_backlight` and `wait_te` may be null when the board has no such line. No heap, no exceptions.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/ports/bus.hpp"

namespace q3d::ports {

struct mcu_hal {
    void* user = nullptr;                                                       // passed to every call
    bool (*spi_write)(void* user, const std::uint8_t* bytes, std::size_t n) = nullptr;  // required
    void (*set_dc)(void* user, bool data) = nullptr;                            // required: false = command
    void (*set_cs)(void* user, bool selected) = nullptr;                        // null: CS tied or by hardware
    void (*set_reset)(void* user, bool asserted) = nullptr;                     // null: no reset line
    void (*set_backlight)(void* user, std::uint8_t level) = nullptr;            // null: no backlight control
    void (*delay_ms)(void* user, std::uint32_t ms) = nullptr;                   // required
    bool (*wait_te)(void* user, std::uint32_t timeout_ms) = nullptr;            // null: TE not wired
    std::size_t max_chunk = 0;                                                  // 0: unlimited
};

class hal_bus {
public:
    explicit constexpr hal_bus(const mcu_hal& hal) : hal_(hal) {}

    // bad_argument when a required callback is missing (checked once, cheaply, per call).
    status command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n) {
        if (!usable() || (n != 0 && params == nullptr)) return status::bad_argument;
        select(true);
        hal_.set_dc(hal_.user, false);
        bool ok = hal_.spi_write(hal_.user, &cmd, 1);
        hal_.set_dc(hal_.user, true);
        if (ok && n != 0) ok = write_chunked(params, n);
        select(false);
        return ok ? status::ok : status::bus_error;
    }
    status pixels(const std::uint8_t* bytes, std::size_t n) {
        if (!usable() || (n != 0 && bytes == nullptr)) return status::bad_argument;
        select(true);
        hal_.set_dc(hal_.user, true);
        const bool ok = write_chunked(bytes, n);
        select(false);
        return ok ? status::ok : status::bus_error;
    }
    status set_reset(bool asserted) {
        if (hal_.set_reset == nullptr) return status::unsupported;
        hal_.set_reset(hal_.user, asserted);
        return status::ok;
    }
    status set_backlight(std::uint8_t level) {
        if (hal_.set_backlight == nullptr) return status::unsupported;
        hal_.set_backlight(hal_.user, level);
        return status::ok;
    }
    void delay_ms(std::uint32_t ms) {
        if (hal_.delay_ms != nullptr) hal_.delay_ms(hal_.user, ms);
    }
    status wait_te(std::uint32_t timeout_ms) {
        if (hal_.wait_te == nullptr) return status::unsupported;
        return hal_.wait_te(hal_.user, timeout_ms) ? status::ok : status::timeout;
    }

private:
    bool usable() const { return hal_.spi_write != nullptr && hal_.set_dc != nullptr && hal_.delay_ms != nullptr; }
    void select(bool on) {
        if (hal_.set_cs != nullptr) hal_.set_cs(hal_.user, on);
    }
    bool write_chunked(const std::uint8_t* p, std::size_t n) {
        const std::size_t limit = hal_.max_chunk == 0 ? n : hal_.max_chunk;
        while (n > 0) {
            const std::size_t k = n < limit ? n : limit;
            if (!hal_.spi_write(hal_.user, p, k)) return false;
            p += k;
            n -= k;
        }
        return true;
    }

    mcu_hal hal_;
};

static_assert(is_bus_v<hal_bus>);
static_assert(has_wait_te_v<hal_bus>);

} // namespace q3d::ports
