// q3d/ports/linux/threaded_bus.hpp - the asynchronous bus contract (async_bus.hpp) over any blocking
// bus, with a sending thread: start_pixels() hands the bytes to the thread and returns, so the caller
// renders the next band while the kernel clocks this one out (spidev's ioctl blocks for the whole
// transfer). Every other call waits for the transfer in flight first, then runs on the caller's thread.
//
//     q3d::ports::bus_adapter<spidev_bus> plain(spi);
//     q3d::ports::linux_io::threaded_bus bus(plain);
//     q3d::ports::panel_driver<q3d::ports::linux_io::threaded_bus> panel(bus, config);
//     render_bands_double(w, h, lines, band_a, band_b, depth, draw, sink);   // band_sink.hpp
//
// Timing figures for q3d-pi --stats: sending_ns() is the time the thread spent in the inner bus,
// waited_ns() the time callers spent blocked waiting for it (0 when rendering is the slower side).
#pragma once
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>

#include "q3d/ports/async_bus.hpp"
#include "q3d/ports/bus.hpp"

namespace q3d::ports::linux_io {

class threaded_bus {
public:
    explicit threaded_bus(bus_interface& inner);
    ~threaded_bus();  // waits for the transfer in flight, stops the thread
    threaded_bus(const threaded_bus&) = delete;
    threaded_bus& operator=(const threaded_bus&) = delete;

    [[nodiscard]] status start_pixels(const std::uint8_t* bytes, std::size_t n);
    [[nodiscard]] status wait();

    [[nodiscard]] status command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n);
    [[nodiscard]] status pixels(const std::uint8_t* bytes, std::size_t n);
    [[nodiscard]] status set_reset(bool asserted);
    [[nodiscard]] status set_backlight(std::uint8_t level);
    void delay_ms(std::uint32_t ms);

    [[nodiscard]] std::uint64_t transfers_started() const { return started_; }
    [[nodiscard]] std::uint64_t sending_ns() const;
    [[nodiscard]] std::uint64_t waited_ns() const { return waited_ns_; }

private:
    void run();
    // Blocks until idle; the failure kept since the last wait() (ok when none).
    status idle(std::unique_lock<std::mutex>& lock);

    bus_interface& inner_;
    mutable std::mutex m_;
    std::condition_variable cv_;
    const std::uint8_t* job_ = nullptr;
    std::size_t len_ = 0;
    bool busy_ = false, stop_ = false;
    status failed_ = status::ok;
    std::uint64_t started_ = 0, sending_ns_ = 0, waited_ns_ = 0;
    std::thread worker_;
};

static_assert(is_async_bus_v<threaded_bus>);

} // namespace q3d::ports::linux_io
