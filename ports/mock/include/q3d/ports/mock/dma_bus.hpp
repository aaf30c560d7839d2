// q3d/ports/mock/dma_bus.hpp - a model of a DMA-driven SPI bus (async_bus.hpp) over recording_bus,
// for tests: what it records is what the wire would carry, and it checks the contract's caller side.
//
// start_pixels() only remembers the buffer and a hash of its bytes (the "DMA" is armed); the bytes go
// into the recording when the transfer completes: at wait(), or when any other call needs the wire.
// If the caller changed the buffer while it was in flight, the completion hash differs and
// `corrupted()` turns true (the recording then shows the changed bytes, as a real DMA would send them).
// `note_work()` is called by the test's draw function: it counts the work done while a transfer was in
// flight, which is the overlap double buffering is for. No heap; no threads.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/ports/async_bus.hpp"
#include "q3d/ports/mock/recording_bus.hpp"

namespace q3d::ports {

class mock_dma_bus {
public:
    explicit constexpr mock_dma_bus(recording_bus& wire) : wire_(wire) {}

    status start_pixels(const std::uint8_t* bytes, std::size_t n) {
        if (n != 0 && bytes == nullptr) return status::bad_argument;
        const status before = complete();  // one transfer in flight at most
        if (before != status::ok) return before;
        if (n == 0) return status::ok;
        ptr_ = bytes;
        len_ = n;
        hash_ = fnv1a(bytes, n);
        ++started_;
        return status::ok;
    }
    status wait() {
        const status s = complete();
        const status first = failed_;
        failed_ = status::ok;
        return s != status::ok ? s : first;
    }

    status command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n) {
        return settle() == status::ok ? wire_.command(cmd, params, n) : status::bus_error;
    }
    status pixels(const std::uint8_t* bytes, std::size_t n) {
        return settle() == status::ok ? wire_.pixels(bytes, n) : status::bus_error;
    }
    status set_reset(bool asserted) { return settle() == status::ok ? wire_.set_reset(asserted) : status::bus_error; }
    status set_backlight(std::uint8_t level) {
        return settle() == status::ok ? wire_.set_backlight(level) : status::bus_error;
    }
    void delay_ms(std::uint32_t ms) {
        (void)settle();
        wire_.delay_ms(ms);
    }

    // The test's draw function calls this once per piece of work (a band drawn).
    constexpr void note_work() {
        ++work_;
        if (busy()) ++overlapped_;
    }
    [[nodiscard]] constexpr bool busy() const { return ptr_ != nullptr; }
    [[nodiscard]] constexpr std::size_t transfers_started() const { return started_; }
    [[nodiscard]] constexpr std::size_t work_noted() const { return work_; }
    [[nodiscard]] constexpr std::size_t work_overlapped() const { return overlapped_; }
    [[nodiscard]] constexpr bool corrupted() const { return corrupted_; }

private:
    static constexpr std::uint32_t fnv1a(const std::uint8_t* p, std::size_t n) {
        std::uint32_t h = 2166136261u;
        for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 16777619u;
        return h;
    }
    // The transfer in flight goes onto the wire now.
    status complete() {
        if (ptr_ == nullptr) return status::ok;
        if (fnv1a(ptr_, len_) != hash_) corrupted_ = true;
        const status s = wire_.pixels(ptr_, len_);
        ptr_ = nullptr;
        len_ = 0;
        return s;
    }
    // Before a blocking call: finish the transfer, keep its failure for the next wait().
    status settle() {
        const status s = complete();
        if (s != status::ok && failed_ == status::ok) failed_ = s;
        return s;
    }

    recording_bus& wire_;
    const std::uint8_t* ptr_ = nullptr;
    std::size_t len_ = 0;
    std::uint32_t hash_ = 0;
    std::size_t started_ = 0, work_ = 0, overlapped_ = 0;
    bool corrupted_ = false;
    status failed_ = status::ok;
};

static_assert(is_async_bus_v<mock_dma_bus>);

} // namespace q3d::ports
