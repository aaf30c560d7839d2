// q3d/raster/plane.hpp - one attribute (depth or a varying) as a plane over the triangle.
//
// Setup (per triangle, 64-bit; plane32.hpp computes the same values in 32 bits for triangles that
// fit setup_fits32): with e1 = b - a, e2 = c - a (subpixels), dA1 = A_b - A_a, dA2 = A_c - A_a,
// area2 = e1.x*e2.y - e1.y*e2.x != 0, the plane's gradient per subpixel is
//     gx = (dA1*e2.y - dA2*e1.y) / area2,   gy = (dA2*e1.x - dA1*e2.x) / area2.
// Stored as 16-fraction-bit values per *pixel*, rounded to nearest and wrapped modulo 2^32:
//     step_x = round(gx * S * 2^16),  step_y = round(gy * S * 2^16),
// and a base at the centre of the reference pixel (rx, ry) = the pixel that holds vertex a:
//     base = A_a * 2^16 + round(2^16 * (gx*ox + gy*oy)) + bias,   (ox, oy) = that centre - a.
// Per span (32-bit, modular uint32: 32x32->32 multiplies, no division):
//     at(x, y) = base + step_x*(x - rx) + step_y*(y - ry)
// and the shader adds step_x per pixel (also modulo 2^32). The value never depends on where a band or
// clip starts, so bands are bit-identical to full frames. Steps whose true value exceeds the int32
// range wrap; values at covered pixel centres lie between the vertex values, so the modular sums
// still give them exactly up to the rounding error below.
//
// Precision: 16 fraction bits; each of base and step is within 0.5 LSB (2^-17 units), so at pixel
// (x, y) the error is at most 0.5 * (1 + |x - rx| + |y - ry|) LSB of 2^-16. Over the whole supported
// range (|x - rx|, |y - ry| <= 2R + 2, R <= 8192) that is below 2^14 LSB = 0.25 units.
// Depth adds bias = ceil(that bound over the triangle's bounding box), so the computed depth is
// never below the exact one (no wrap below 0 near the near plane) and stays below 65536.0.
// Overflow: |dA| < 2^16 and coordinate differences <= 2^(w+1+N) (+ one pixel) keep
// |dA1*e2.y - dA2*e1.y| * 2^(16+N) <= 2^61.1 and area2 <= 2^41.1: every 64-bit product fits.
#pragma once
#include <cstdint>

#include "q3d/raster/int_math.hpp"

namespace q3d::detail {

// No default member initialisers: a triangle's planes are written once by their set-up, never zeroed
// first (that was a memset per triangle on the Cortex-M0); `plane p{}` still gives zeros.
struct plane {
    std::uint32_t base;    // value at the reference pixel centre, 16 fraction bits (modular)
    std::uint32_t step_x;  // per pixel, 16 fraction bits (modular)
    std::uint32_t step_y;
    std::int32_t rx, ry;

    // Value at the centre of pixel (x, y): per span, 32-bit modular arithmetic only.
    [[nodiscard]] constexpr std::uint32_t at(std::int32_t x, std::int32_t y) const {
        return base + step_x * static_cast<std::uint32_t>(x - rx) + step_y * static_cast<std::uint32_t>(y - ry);
    }
};

// The triangle-wide part of the plane setup, shared by all attributes.
struct plane_frame {
    std::int64_t e1x, e1y, e2x, e2y;  // b - a, c - a in subpixels
    std::int64_t area2;               // |area2| > 0
    bool negative;                    // the true area2 is negative: numerators change sign
    std::int64_t ox, oy;              // reference pixel centre minus a, in (-S/2, S/2]
    std::int32_t rx, ry;              // reference pixel (holds vertex a)
    int sub_bits;
};

[[nodiscard]] constexpr plane_frame make_plane_frame(std::int64_t ax, std::int64_t ay, std::int64_t bx,
                                                     std::int64_t by, std::int64_t cx, std::int64_t cy,
                                                     int sub_bits) {
    plane_frame f{};
    f.e1x = bx - ax;
    f.e1y = by - ay;
    f.e2x = cx - ax;
    f.e2y = cy - ay;
    const std::int64_t area2 = f.e1x * f.e2y - f.e1y * f.e2x;
    f.negative = area2 < 0;
    f.area2 = f.negative ? -area2 : area2;  // the divisions need a positive divisor
    const std::int64_t s = std::int64_t(1) << sub_bits;
    f.rx = static_cast<std::int32_t>(ax >> sub_bits);
    f.ry = static_cast<std::int32_t>(ay >> sub_bits);
    f.ox = f.rx * s + s / 2 - ax;
    f.oy = f.ry * s + s / 2 - ay;
    f.sub_bits = sub_bits;
    return f;
}

// Plane of an attribute with vertex values va, vb, vc (|v| < 2^16 apart), plus `bias` (raw) on the base.
[[nodiscard]] constexpr plane make_plane(const plane_frame& f, std::int64_t va, std::int64_t vb, std::int64_t vc,
                                         std::int64_t bias) {
    const std::int64_t d1 = vb - va, d2 = vc - va;
    const std::int64_t sign = f.negative ? -1 : 1;
    const std::int64_t num_x = sign * (d1 * f.e2y - d2 * f.e1y);
    const std::int64_t num_y = sign * (d2 * f.e1x - d1 * f.e2x);
    const std::int64_t scale = std::int64_t(1) << (16 + f.sub_bits);
    plane p{};
    p.step_x = low32(round_half_up_div(num_x * scale, f.area2));
    p.step_y = low32(round_half_up_div(num_y * scale, f.area2));
    const std::int64_t frac = round_half_up_div((num_x * f.ox + num_y * f.oy) * 65536, f.area2);
    p.base = low32(va * 65536 + frac + bias);
    p.rx = f.rx;
    p.ry = f.ry;
    return p;
}

} // namespace q3d::detail
