// examples/firmware/spi_dma_bus.hpp - q3d's bus contract over the board's SPI + DMA, asynchronous.
//
// A bus (q3d/ports/bus.hpp: command, pixels, set_reset, set_backlight, delay_ms) and an asynchronous
// bus (q3d/ports/async_bus.hpp: start_pixels, wait), so render_bands_double can draw band n+1 while the
// DMA sends band n. The rules of the asynchronous contract, kept here:
//   - one transfer in flight: start_pixels waits for the previous one first;
//   - everything that touches D/C, CS or the wire waits for the transfer in flight first;
//   - a transfer longer than one DMA descriptor is sent as blocking chunks, the last one started.
// CS stays selected while a transfer is in flight and is released by wait().
#pragma once
#include <cstddef>
#include <cstdint>

#include "board.hpp"
#include "q3d/ports/async_bus.hpp"
#include "q3d/status.hpp"

namespace example {

class spi_dma_bus {
public:
    q3d::status command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n) {
        if (n != 0 && params == nullptr) return q3d::status::bad_argument;
        if (!idle()) return q3d::status::bus_error;
        board::set_cs(true);
        board::set_dc(false);
        board::spi_write(&cmd, 1);
        board::set_dc(true);
        if (n != 0) board::spi_write(params, n);
        board::set_cs(false);
        return q3d::status::ok;
    }
    q3d::status pixels(const std::uint8_t* bytes, std::size_t n) {
        const q3d::status s = start_pixels(bytes, n);
        return s == q3d::status::ok ? wait() : s;
    }
    q3d::status start_pixels(const std::uint8_t* bytes, std::size_t n) {
        if (n != 0 && bytes == nullptr) return q3d::status::bad_argument;
        if (!idle()) return q3d::status::bus_error;
        if (n == 0) return q3d::status::ok;
        board::set_cs(true);
        board::set_dc(true);
        for (; n > board::spi_dma_max; bytes += board::spi_dma_max, n -= board::spi_dma_max)
            board::spi_write(bytes, board::spi_dma_max);
        board::spi_start(bytes, n);
        in_flight_ = true;
        return q3d::status::ok;
    }
    q3d::status wait() { return idle() ? q3d::status::ok : q3d::status::bus_error; }
    q3d::status set_reset(bool asserted) {
        if (!idle()) return q3d::status::bus_error;
        board::set_reset(asserted);
        return q3d::status::ok;
    }
    q3d::status set_backlight(std::uint8_t) { return q3d::status::unsupported; }  // tied on
    void delay_ms(std::uint32_t ms) {
        (void)idle();
        board::delay_ms(ms);
    }

private:
    // Completes the transfer in flight, if any; false if it failed.
    bool idle() {
        if (!in_flight_) return true;
        in_flight_ = false;
        const bool ok = board::spi_wait();
        board::set_cs(false);
        return ok;
    }
    bool in_flight_ = false;
};

static_assert(q3d::ports::is_async_bus_v<spi_dma_bus>);

} // namespace example
