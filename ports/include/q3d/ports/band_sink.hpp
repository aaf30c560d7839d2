// q3d/ports/band_sink.hpp - stream finished bands from render_bands straight to the glass.
//
//     q3d::ports::band_sink<Bus> sink(driver);
//     status s = q3d::render_bands<q3d::rgb565_be>(w, h, lines, colour, depth, draw, sink.callback<q3d::rgb565_be>());
//
// A 240x240 RGB565 scene rendered in 16-line bands needs 7,680 bytes of colour RAM instead of 115,200.
// The sink returns each band's status (render_bands stops at the first failure) and also keeps the
// first failure in result(), for loops that ignore the return value.
// With a `Diff` (frame_diff or row_hash_diff from partial.hpp) only the changed parts are sent.
#pragma once
#include "q3d/ports/driver.hpp"
#include "q3d/target.hpp"

namespace q3d::ports {

template <class Bus>
class band_sink {
public:
    explicit band_sink(panel_driver<Bus>& driver) : drv_(driver) {}

    template <class F>
    status operator()(const framebuffer<F>& band) {
        if (result_ == status::ok) result_ = drv_.write_band(band);
        return result_;
    }

    // A callable taking `const framebuffer<F>&` (for APIs that want a plain lambda).
    template <class F>
    [[nodiscard]] auto callback() {
        return [this](const framebuffer<F>& band) { return (*this)(band); };
    }

    [[nodiscard]] status result() const { return result_; }
    void clear() { result_ = status::ok; }

private:
    panel_driver<Bus>& drv_;
    status result_ = status::ok;
};

// The same with partial updates: each band goes through `diff.send_band(driver, band)`.
template <class Bus, class Diff>
class diff_band_sink {
public:
    diff_band_sink(panel_driver<Bus>& driver, Diff& diff) : drv_(driver), diff_(diff) {}

    template <class F>
    status operator()(const framebuffer<F>& band) {
        if (result_ == status::ok) result_ = diff_.send_band(drv_, band);
        return result_;
    }
    template <class F>
    [[nodiscard]] auto callback() {
        return [this](const framebuffer<F>& band) { return (*this)(band); };
    }
    [[nodiscard]] status result() const { return result_; }
    void clear() { result_ = status::ok; }

private:
    panel_driver<Bus>& drv_;
    Diff& diff_;
    status result_ = status::ok;
};

} // namespace q3d::ports
