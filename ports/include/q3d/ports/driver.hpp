// q3d/ports/driver.hpp - a MIPI DCS panel driven over any bus: init, orientation, windows, pixels.
//
// `panel_driver<Bus>` holds a reference to the bus and a copy of the panel's constants (so a caller can
// adjust a copy, e.g. for a module with other offsets). Windows are given in logical pixels of the
// current orientation, half-open like q3d::rect; the driver adds the per-rotation offset and sends
// CASET/RASET with inclusive ends, then RAMWR. Every byte the driver puts on the bus is counted in
// `stats()` (command bytes, parameter bytes, pixel bytes) so partial updates can report bytes per frame.
//
// Costs: setup paths (init, windows) are a few dozen bytes each; pixel paths are per-pixel shifts and
// masks only (32-bit), and stream caller memory straight to the bus when the format is the wire format.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/ports/async_bus.hpp"
#include "q3d/ports/bus.hpp"
#include "q3d/ports/panel_config.hpp"
#include "q3d/ports/wire.hpp"
#include "q3d/target.hpp"

namespace q3d::ports {

struct wire_stats {
    std::uint32_t commands = 0;      // command bytes (DC low)
    std::uint32_t param_bytes = 0;   // parameter bytes of commands (DC high, command clock)
    std::uint32_t pixel_bytes = 0;   // pixel bytes (DC high, pixel clock)
    std::uint32_t windows = 0;       // CASET/RASET/RAMWR triples
    [[nodiscard]] constexpr std::uint32_t total() const { return commands + param_bytes + pixel_bytes; }
};

template <class Bus>
class panel_driver {
    static_assert(is_bus_v<Bus>, "Bus does not satisfy the bus contract (see q3d/ports/bus.hpp)");

public:
    // Bytes of the stack buffer used to convert formats that do not stream as is (a multiple of 2 and 3).
    static constexpr std::size_t convert_chunk = 96;

    panel_driver(Bus& bus, const panel_config& config) : bus_(bus), cfg_(config) {}

    // Hardware reset (when the bus has a reset line), SWRESET, the vendor table, SLPOUT, COLMOD,
    // MADCTL, inversion, NORON, DISPON. bad_argument for a rotation > 3 or invalid constants.
    [[nodiscard]] status init(orientation o = {}) {
        if (o.rotation > 3 || !panel_config_valid(cfg_)) return status::bad_argument;
        status s = hardware_reset();
        const bool hw_reset = s == status::ok;
        if (s != status::ok && s != status::unsupported) return s;
        if ((s = send(dcs::swreset)) != status::ok) return s;
        bus_.delay_ms(hw_reset ? 5u : 120u);
        if ((s = send_table(cfg_.init, cfg_.init_len)) != status::ok) return s;
        if ((s = send(dcs::slpout)) != status::ok) return s;
        bus_.delay_ms(cfg_.slpout_wait_ms);
        sleeping_ = false;
        const std::uint8_t colmod = cfg_.colmod;
        if ((s = send(dcs::colmod, &colmod, 1)) != status::ok) return s;
        if ((s = set_orientation(o)) != status::ok) return s;
        if ((s = send(cfg_.invert ? dcs::invon : dcs::invoff)) != status::ok) return s;
        if ((s = send(dcs::noron)) != status::ok) return s;
        return display_on(true);
    }

    // MADCTL for the orientation; later windows use its offsets and logical size.
    [[nodiscard]] status set_orientation(orientation o) {
        if (o.rotation > 3) return status::bad_argument;
        const std::uint8_t m = madctl_for(cfg_, o);
        const status s = send(dcs::madctl, &m, 1);
        if (s == status::ok) orient_ = o;
        return s;
    }

    [[nodiscard]] status display_on(bool on) {
        const status s = send(on ? dcs::dispon : dcs::dispoff);
        if (s == status::ok && on) bus_.delay_ms(cfg_.dispon_wait_ms);
        return s;
    }

    // Sleep in / out, with the controller's 120 ms settle time after each (required before the next).
    [[nodiscard]] status sleep(bool asleep) {
        const status s = send(asleep ? dcs::slpin : dcs::slpout);
        if (s != status::ok) return s;
        bus_.delay_ms(asleep ? 120u : cfg_.slpout_wait_ms);
        sleeping_ = asleep;
        return s;
    }

    [[nodiscard]] status set_inversion(bool on) { return send(on ? dcs::invon : dcs::invoff); }

    // The tearing-effect output: on (V-blank pulses only) or off. Pair with wait_te() to start a frame
    // just after the controller's refresh passed the top.
    [[nodiscard]] status set_tearing_effect(bool on) {
        const std::uint8_t mode = 0x00;
        return on ? send(dcs::teon, &mode, 1) : send(dcs::teoff);
    }
    [[nodiscard]] status wait_te(std::uint32_t timeout_ms) {
        if constexpr (has_wait_te_v<Bus>) {
            return bus_.wait_te(timeout_ms);
        } else {
            (void)timeout_ms;
            return status::unsupported;
        }
    }

    [[nodiscard]] status set_backlight(std::uint8_t level) { return bus_.set_backlight(level); }

    // Asynchronous pixels (async_bus.hpp). While on, pixels that stream as they are in memory (a band
    // or frame already in the wire format) are started with bus.start_pixels() and the write returns
    // with them in flight: the caller keeps that memory unchanged until wait(). Converted pixels and
    // fills are still sent synchronously. Returns false (and stays synchronous) for a blocking bus.
    bool set_async(bool on) {
        async_ = on && is_async_bus_v<Bus>;
        return async_ == on;
    }
    [[nodiscard]] bool async() const { return async_; }
    // The transfer in flight finished (ok at once on a blocking bus); the first failure since the last wait.
    [[nodiscard]] status wait() {
        if constexpr (is_async_bus_v<Bus>) {
            return bus_.wait();
        } else {
            return status::ok;
        }
    }

    // CASET/RASET/RAMWR for logical pixels [r.x0, r.x1) x [r.y0, r.y1); bad_argument when r is empty or
    // not inside the glass. The pixels that follow fill it row by row.
    [[nodiscard]] status set_window(rect r) {
        if (r.empty() || r.x0 < 0 || r.y0 < 0 || r.x1 > width() || r.y1 > height()) return status::bad_argument;
        const xy_offset off = offset_for(cfg_, orient_);
        const std::uint8_t cols[4] = {hi(r.x0 + off.x), lo(r.x0 + off.x), hi(r.x1 - 1 + off.x), lo(r.x1 - 1 + off.x)};
        const std::uint8_t rows[4] = {hi(r.y0 + off.y), lo(r.y0 + off.y), hi(r.y1 - 1 + off.y), lo(r.y1 - 1 + off.y)};
        status s = send(dcs::caset, cols, 4);
        if (s == status::ok) s = send(dcs::raset, rows, 4);
        if (s == status::ok) s = send(dcs::ramwr);
        if (s == status::ok) ++stats_.windows;
        return s;
    }

    // Raw wire bytes continuing the current RAMWR.
    [[nodiscard]] status write_bytes(const std::uint8_t* bytes, std::size_t n) {
        if (n == 0) return status::ok;
        if (bytes == nullptr) return status::bad_argument;
        stats_.pixel_bytes += static_cast<std::uint32_t>(n);
        return bus_.pixels(bytes, n);
    }

    // n pixels of any pixel.hpp format, converted to the panel's wire format when needed. Asynchronous
    // (see set_async) when they stream as is: px must then stay unchanged until wait().
    template <class F>
    [[nodiscard]] status write_pixels(const F* px, std::size_t n) {
        return write_pixels_from(px, n, async_);
    }

    // The rectangle r (logical) from rows of `stride` pixels starting at `first` (the pixel at r.x0, r.y0).
    template <class F>
    [[nodiscard]] status write_rect(rect r, const F* first, int stride) {
        if (first == nullptr || stride < r.width()) return status::bad_argument;
        status s = set_window(r);
        if (s != status::ok) return s;
        const std::size_t w = static_cast<std::size_t>(r.width());
        if (stride == r.width()) return write_pixels(first, w * static_cast<std::size_t>(r.height()));
        for (int y = 0; y < r.height() && s == status::ok; ++y)
            s = write_pixels(first + static_cast<std::ptrdiff_t>(y) * stride, w);
        return s;
    }

    // A finished band (or a full frame) of a framebuffer as wide as the glass, at its origin_y. The
    // window opened for a band reaches the bottom of the glass, so the next band (starting where this
    // one ended, with no other command in between) continues the same RAMWR: one window per frame,
    // not one per band (each window costs 11 bytes and, on Linux, several system calls).
    template <class F>
    [[nodiscard]] status write_band(const framebuffer<F>& band) {
        if (band.validate() != status::ok || band.width() != width()) return status::bad_argument;
        const rect b = band.bounds();
        if (b.y0 < 0 || b.y1 > height()) return status::bad_argument;
        status s = status::ok;
        if (!(streaming_ && b.y0 == stream_next_y_)) {
            if ((s = set_window(rect{0, b.y0, width(), height()})) != status::ok) return s;
            streaming_ = true;
        }
        const std::size_t w = static_cast<std::size_t>(b.width());
        if (band.stride() == b.width()) {
            s = write_pixels(band.row(b.y0), w * static_cast<std::size_t>(b.height()));
        } else {
            for (int y = b.y0; y < b.y1 && s == status::ok; ++y) s = write_pixels(band.row(y), w);
        }
        stream_next_y_ = b.y1;
        if (s != status::ok || b.y1 == height()) streaming_ = false;
        return s;
    }

    // One colour over a rectangle (clearing the glass after init hides the memory's power-up noise).
    template <class F>
    [[nodiscard]] status fill_rect(rect r, F colour) {
        status s = set_window(r);
        F line[32];
        for (F& p : line) p = colour;
        std::size_t left = static_cast<std::size_t>(r.width()) * static_cast<std::size_t>(r.height());
        while (s == status::ok && left > 0) {
            const std::size_t k = left < 32 ? left : 32;
            s = write_pixels_from(line, k, false);  // the line lives on this stack: never left in flight
            left -= k;
        }
        return s;
    }

    [[nodiscard]] int width() const { return logical_width(cfg_, orient_); }
    [[nodiscard]] int height() const { return logical_height(cfg_, orient_); }
    [[nodiscard]] orientation current_orientation() const { return orient_; }
    [[nodiscard]] const panel_config& config() const { return cfg_; }
    [[nodiscard]] int bytes_per_pixel() const { return cfg_.bytes_per_pixel(); }
    [[nodiscard]] bool sleeping() const { return sleeping_; }
    [[nodiscard]] const wire_stats& stats() const { return stats_; }
    void reset_stats() { stats_ = wire_stats{}; }
    [[nodiscard]] Bus& bus() { return bus_; }

    // One command with parameters, counted (for vendor commands the constants do not cover).
    [[nodiscard]] status send(std::uint8_t cmd, const std::uint8_t* params = nullptr, std::size_t n = 0) {
        streaming_ = false;  // any command ends a band stream's RAMWR
        stats_.commands += 1;
        stats_.param_bytes += static_cast<std::uint32_t>(n);
        return bus_.command(cmd, params, n);
    }

private:
    static constexpr std::uint8_t hi(int v) { return static_cast<std::uint8_t>((static_cast<unsigned>(v) >> 8) & 0xFFu); }
    static constexpr std::uint8_t lo(int v) { return static_cast<std::uint8_t>(static_cast<unsigned>(v) & 0xFFu); }

    // Reset low for 1 ms (the controllers want 10 us .. 1 ms), then 120 ms before the first command.
    status hardware_reset() {
        status s = bus_.set_reset(true);
        if (s != status::ok) return s;
        bus_.delay_ms(1);
        if ((s = bus_.set_reset(false)) != status::ok) return s;
        bus_.delay_ms(120);
        return status::ok;
    }

    template <class F>
    status write_pixels_from(const F* px, std::size_t n, bool may_defer) {
        if (n == 0) return status::ok;
        if (px == nullptr) return status::bad_argument;
        const int bpp = cfg_.bytes_per_pixel();
        if (streams_as_is<F>(bpp)) {
            const auto* bytes = reinterpret_cast<const std::uint8_t*>(px);
            if constexpr (is_async_bus_v<Bus>) {
                if (may_defer) {
                    stats_.pixel_bytes += static_cast<std::uint32_t>(n * sizeof(F));
                    return bus_.start_pixels(bytes, n * sizeof(F));
                }
            } else {
                (void)may_defer;
            }
            return write_bytes(bytes, n * sizeof(F));
        }
        std::uint8_t buf[convert_chunk];
        for (std::size_t done = 0; done < n;) {
            const std::size_t k = encode_pixels(px + done, n - done, bpp, buf, sizeof buf);
            if (k == 0) return status::unsupported;  // not a 2 or 3 byte format
            const status s = write_bytes(buf, k * static_cast<std::size_t>(bpp));
            if (s != status::ok) return s;
            done += k;
        }
        return status::ok;
    }

    status send_table(const std::uint8_t* table, std::size_t len) {
        if (table == nullptr) return len == 0 ? status::ok : status::bad_argument;
        init_table_reader r(table, len);
        init_table_reader::entry e;
        while (r.next(e)) {
            const status s = send(e.cmd, e.params, e.n);
            if (s != status::ok) return s;
            if (e.delay_ms != 0) bus_.delay_ms(e.delay_ms);
        }
        return r.malformed() ? status::bad_argument : status::ok;
    }

    Bus& bus_;
    panel_config cfg_;
    orientation orient_{};
    wire_stats stats_{};
    bool sleeping_ = true;
    bool async_ = false;      // start_pixels for the caller's wire-format memory (set_async)
    bool streaming_ = false;  // a write_band RAMWR is open and continues at stream_next_y_
    int stream_next_y_ = 0;
};

} // namespace q3d::ports
