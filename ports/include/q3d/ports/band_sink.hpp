// q3d/ports/band_sink.hpp - stream finished bands straight to the glass, single or double-buffered.
//
//     q3d::ports::band_sink<Bus> sink(driver);                     // whole bands
//     q3d::ports::band_sink<Bus, q3d::ports::row_hash_diff<F>> sink(driver, diff);  // changed parts only
//     status s = q3d::render_bands<F>(w, h, lines, colour, depth, draw, sink.callback<F>());
//
// A 240x240 RGB565 scene rendered in 16-line bands needs 7,680 bytes of colour RAM instead of 115,200.
// The sink returns each band's status (render_bands stops at the first failure) and also keeps the
// first failure in result(), for loops that ignore the return value. A `Diff` (frame_diff or
// row_hash_diff from partial.hpp, anything with `send_band(driver, band)`) sends only what changed;
// `diff_band_sink<Bus, Diff>` is the same class under its older name.
//
// Double-buffered (render_bands_double below): two band buffers; band n+1 is rendered into one while
// band n is on the wire from the other, over an asynchronous bus (async_bus.hpp). With a blocking bus
// the same call sends the same bytes, one band after the other.
#pragma once
#include <cstdint>
#include <type_traits>

#include "q3d/depth.hpp"
#include "q3d/ports/driver.hpp"
#include "q3d/target.hpp"

namespace q3d::ports {

// The Diff of a sink that sends every band whole (a full update per frame).
struct whole_bands {
    template <class Bus, class F>
    [[nodiscard]] status send_band(panel_driver<Bus>& drv, const framebuffer<F>& band) {
        return drv.write_band(band);
    }
};

template <class Bus, class Diff = whole_bands>
class band_sink {
public:
    template <class D = Diff, class = std::enable_if_t<std::is_same_v<D, whole_bands>>>
    explicit band_sink(panel_driver<Bus>& driver) : drv_(driver), diff_(&whole_) {}
    band_sink(panel_driver<Bus>& driver, Diff& diff) : drv_(driver), diff_(&diff) {}
    band_sink(const band_sink&) = delete;  // diff_ may point at whole_
    band_sink& operator=(const band_sink&) = delete;

    template <class F>
    status operator()(const framebuffer<F>& band) {
        if (result_ == status::ok) result_ = diff_->send_band(drv_, band);
        return result_;
    }

    // A callable taking `const framebuffer<F>&` (for APIs that want a plain lambda).
    template <class F>
    [[nodiscard]] auto callback() {
        return [this](const framebuffer<F>& band) { return (*this)(band); };
    }

    [[nodiscard]] status result() const { return result_; }
    void clear() { result_ = status::ok; }
    [[nodiscard]] panel_driver<Bus>& driver() { return drv_; }

private:
    panel_driver<Bus>& drv_;
    whole_bands whole_{};
    Diff* diff_;
    status result_ = status::ok;
};

template <class Bus, class Diff>
using diff_band_sink = band_sink<Bus, Diff>;

// A frame of width x height in bands of band_lines rows, alternating between two caller-owned band
// buffers (width * band_lines pixels each). For band n: draw into one buffer (draw(framebuffer<F>&,
// depth_buffer*) -> status, as render_bands; depth_band may be null), then wait for band n-1's transfer
// (it reads the other buffer), then hand band n to the sink, which starts its transfer and returns. So
// drawing band n+1 overlaps sending band n, and a buffer is never drawn into while it is on the wire.
// The driver is switched to asynchronous pixels for the frame and back; the last transfer is waited for
// before returning. Bytes, order and glass are those of render_bands with the same sink. The first
// failure (draw, sink, or a transfer) stops the frame and is returned, after the transfer in flight
// finished. bad_argument for non-positive sizes or a null band buffer.
template <class F, class Bus, class Diff, class DrawFn>
[[nodiscard]] status render_bands_double(int width, int height, int band_lines, F* band_a, F* band_b,
                                         std::uint16_t* depth_band, DrawFn&& draw, band_sink<Bus, Diff>& sink) {
    if (width <= 0 || height <= 0 || band_lines <= 0 || band_a == nullptr || band_b == nullptr)
        return status::bad_argument;
    panel_driver<Bus>& drv = sink.driver();
    const bool was_async = drv.async();
    drv.set_async(true);
    status s = status::ok;
    F* const buffers[2] = {band_a, band_b};
    int n = 0;
    for (int y0 = 0; y0 < height && s == status::ok; y0 += band_lines, ++n) {
        const int rows = height - y0 < band_lines ? height - y0 : band_lines;
        framebuffer<F> band(buffers[n & 1], width, rows, width, y0);
        depth_buffer depth(depth_band, width, rows, width, y0);
        if (depth_band != nullptr) depth.clear(0xFFFF);
        s = draw(band, depth_band != nullptr ? &depth : nullptr);
        const status sent = drv.wait();  // band n-1 is off the wire: its buffer is free for band n+1
        if (s == status::ok) s = sent;
        if (s == status::ok) s = sink(static_cast<const framebuffer<F>&>(band));
    }
    const status last = drv.wait();
    drv.set_async(was_async);
    return s != status::ok ? s : last;
}

} // namespace q3d::ports
