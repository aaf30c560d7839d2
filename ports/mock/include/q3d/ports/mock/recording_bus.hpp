// q3d/ports/mock/recording_bus.hpp - a bus that records what a logic analyser would see, into a
// caller-owned array, and can be told to fail (for testing error paths).
//
// Each entry is 16 bits: the top nibble says what it is, the low 12 bits carry the value.
//     0x00bb  data byte bb (DC high: a parameter or a pixel byte)
//     0x10bb  command byte bb (DC low)
//     0x2000 / 0x2001  RESET released / asserted
//     0x30ll  backlight level ll
//     0x4mmm  delay of 0xmmm ms (delays above 4095 ms are recorded as several entries)
// When the array is full, further events are dropped, `overflowed()` turns true and calls return
// status::buffer_too_small, so a too-small log can never pass a golden test by accident.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/ports/bus.hpp"

namespace q3d::ports {

class recording_bus {
public:
    enum kind : std::uint16_t { data = 0x0000, cmd = 0x1000, reset = 0x2000, backlight = 0x3000, delay = 0x4000 };
    // Helpers for writing expected logs.
    static constexpr std::uint16_t c(std::uint8_t b) { return static_cast<std::uint16_t>(cmd | b); }
    static constexpr std::uint16_t d(std::uint8_t b) { return static_cast<std::uint16_t>(data | b); }
    static constexpr std::uint16_t ms(std::uint16_t v) { return static_cast<std::uint16_t>(delay | (v & 0xFFFu)); }

    constexpr recording_bus(std::uint16_t* log, std::size_t capacity) : log_(log), cap_(capacity) {}

    // Calls after the first `n` succeed fail with bus_error (counting command, pixels, reset, backlight).
    constexpr void fail_after(std::size_t n) { fail_after_ = n; }
    // Boards without a reset line / backlight pin answer unsupported.
    constexpr void set_has_reset(bool v) { has_reset_ = v; }
    constexpr void set_has_backlight(bool v) { has_backlight_ = v; }

    status command(std::uint8_t c_, const std::uint8_t* params, std::size_t n) {
        if (failing()) return status::bus_error;
        if (n != 0 && params == nullptr) return status::bad_argument;
        put(static_cast<std::uint16_t>(cmd | c_));
        for (std::size_t i = 0; i < n; ++i) put(params[i]);
        return result();
    }
    status pixels(const std::uint8_t* bytes, std::size_t n) {
        if (failing()) return status::bus_error;
        if (n != 0 && bytes == nullptr) return status::bad_argument;
        for (std::size_t i = 0; i < n; ++i) put(bytes[i]);
        return result();
    }
    status set_reset(bool asserted) {
        if (!has_reset_) return status::unsupported;
        if (failing()) return status::bus_error;
        put(static_cast<std::uint16_t>(reset | (asserted ? 1u : 0u)));
        return result();
    }
    status set_backlight(std::uint8_t level) {
        if (!has_backlight_) return status::unsupported;
        if (failing()) return status::bus_error;
        put(static_cast<std::uint16_t>(backlight | level));
        return result();
    }
    void delay_ms(std::uint32_t v) {
        total_delay_ms_ += v;
        do {
            const std::uint32_t part = v > 0xFFFu ? 0xFFFu : v;
            put(static_cast<std::uint16_t>(delay | part));
            v -= part;
        } while (v > 0);
    }

    [[nodiscard]] constexpr const std::uint16_t* log() const { return log_; }
    [[nodiscard]] constexpr std::size_t size() const { return size_; }
    [[nodiscard]] constexpr bool overflowed() const { return overflow_; }
    [[nodiscard]] constexpr std::uint32_t total_delay_ms() const { return total_delay_ms_; }
    constexpr void clear() { size_ = 0; overflow_ = false; }

private:
    bool failing() {
        if (fail_after_ == 0) return true;
        if (fail_after_ != static_cast<std::size_t>(-1)) --fail_after_;
        return false;
    }
    void put(std::uint16_t e) {
        if (size_ < cap_) log_[size_++] = e;
        else overflow_ = true;
    }
    status result() const { return overflow_ ? status::buffer_too_small : status::ok; }

    std::uint16_t* log_;
    std::size_t cap_;
    std::size_t size_ = 0;
    std::size_t fail_after_ = static_cast<std::size_t>(-1);
    std::uint32_t total_delay_ms_ = 0;
    bool overflow_ = false, has_reset_ = true, has_backlight_ = true;
};

static_assert(is_bus_v<recording_bus>);

} // namespace q3d::ports
