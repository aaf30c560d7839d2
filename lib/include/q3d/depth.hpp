// q3d/depth.hpp - the optional 16-bit depth buffer.
//
// depth_buffer is a view over caller-owned uint16_t with the same row and band geometry as
// framebuffer (target.hpp): it holds rows [y0, y0 + height) of a frame `width` pixels wide, so a band
// renderer moves y0 from band to band exactly as it does for the colour band. no_depth is an empty
// type: a shader templated on it compiles the depth test away, and a scene without depth pays nothing.
//
// Convention: smaller is nearer; 0 is the near plane, 65535 the far plane (mapping by the geometry
// stage). A fragment passes when its depth is strictly smaller than the stored value, so clear() to
// 0xFFFF (the default) lets everything nearer than the far plane pass.
// Precision: stored values are 16-bit integers. Along spans the rasterizer carries depth as 16.16; at a
// pixel centre it is never below the exact plane value and at most (2 + ex + ey) * 2^-16 above it, ex and
// ey the triangle's bounding-box size in pixels (raster/plane.hpp): under 0.5 units over the whole
// supported range, so the integer a shader stores (z >> 16) is the exact depth rounded down, or one more.
#pragma once
#include <cstdint>

#include "q3d/status.hpp"
#include "q3d/target.hpp"

namespace q3d {

struct no_depth {};

class depth_buffer {
public:
    constexpr depth_buffer() = default;
    // stride in entries (>= width); `data` holds stride * height values, owned by the caller.
    constexpr depth_buffer(std::uint16_t* data, int width, int height, int stride = 0, int y0 = 0)
        : px_(data), w_(width), h_(height), stride_(stride > 0 ? stride : width), y0_(y0) {}

    // bad_argument for a null buffer or sizes that are not positive or inconsistent.
    [[nodiscard]] constexpr status validate() const {
        return (px_ == nullptr || w_ <= 0 || h_ <= 0 || stride_ < w_) ? status::bad_argument : status::ok;
    }

    [[nodiscard]] constexpr rect bounds() const { return {0, y0_, w_, y0_ + h_}; }
    [[nodiscard]] constexpr int width() const { return w_; }
    [[nodiscard]] constexpr int height() const { return h_; }
    [[nodiscard]] constexpr int stride() const { return stride_; }
    constexpr void set_origin_y(int y0) { y0_ = y0; }
    [[nodiscard]] constexpr int origin_y() const { return y0_; }

    [[nodiscard]] constexpr std::uint16_t* row(int y) { return px_ + static_cast<long>(y - y0_) * stride_; }
    [[nodiscard]] constexpr const std::uint16_t* row(int y) const {
        return px_ + static_cast<long>(y - y0_) * stride_;
    }
    [[nodiscard]] constexpr std::uint16_t& at(int x, int y) { return row(y)[x]; }
    [[nodiscard]] constexpr std::uint16_t at(int x, int y) const { return row(y)[x]; }
    [[nodiscard]] constexpr std::uint16_t* data() { return px_; }

    // Sets every entry of the view (all rows, `width` entries each) to `value`. No-op on an invalid view.
    constexpr void clear(std::uint16_t value = 0xFFFF) {
        if (validate() != status::ok) return;
        for (int y = 0; y < h_; ++y) {
            std::uint16_t* r = px_ + static_cast<long>(y) * stride_;
            for (int x = 0; x < w_; ++x) r[x] = value;
        }
    }

private:
    std::uint16_t* px_ = nullptr;
    int w_ = 0, h_ = 0, stride_ = 0, y0_ = 0;
};

} // namespace q3d
