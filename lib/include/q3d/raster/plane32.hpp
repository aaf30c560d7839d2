// q3d/raster/plane32.hpp - the same planes as plane.hpp, set up in 32 bits without a division.
//
// For triangles whose bounding box (ex x ey subpixels) satisfies setup_fits32 (rasterize.hpp):
// ex, ey <= 16383 and ex*ey <= 2^(30-N). Then every quantity of plane.hpp's formulas fits int32:
//     |e|, |area2| <= ex*ey <= 2^26,   |num| = |dA1*e2.y - dA2*e1.y| <= 65535 * 2 * 16383 < 2^31,
// and the three rounded divisions per attribute by A = |area2| become exact reciprocal
// multiplications (divisor_u31, math/intdiv.hpp; one 64/32 division per triangle builds it):
//   num = q*A + r (floor, 0 <= r < A)
//   step = round(num * 2^(16+N) / A) = q * 2^(16+N) + round(r * 2^(16+N) / A)           (mod 2^32)
//   frac = round((num_x*ox + num_y*oy) * 2^16 / A): with s = r_x*ox + r_y*oy = q'*A + r'
//          (|s| < A*S <= 2^30), frac = (q_x*ox + q_y*oy + q') * 2^16 + round(r' * 2^16 / A)
// each "round" being round-half-up as in plane.hpp. The whole parts are formed modulo 2^32 (uint32),
// which is all plane.hpp keeps of them (low32), so the results are bit-identical to the 64-bit set-up
// (tests/raster/test_planes.cpp compares both on every triangle it draws). Cost per attribute: 2
// products for the numerators, 4 floor/fraction reciprocal steps (one 32x32->64 product each), no
// division; per triangle: the area and one divisor_u31. Where a 64-bit division is one instruction
// (x86-64, AArch64: reciprocal_planes is false) plane.hpp's divisions are cheaper and the rasterizer
// uses those for the exact planes (depth; varyings with raster_config::exact_varyings); the results
// are the same either way. The default varying planes are make_plane_fast's (below) on every CPU.
#pragma once
#include <cstdint>

#include "q3d/math/intdiv.hpp"
#include "q3d/raster/plane.hpp"

namespace q3d::detail {

#if defined(__x86_64__) || defined(__aarch64__) || defined(_M_X64) || defined(_M_ARM64)
inline constexpr bool reciprocal_planes = false;
#else
inline constexpr bool reciprocal_planes = true;  // 32-bit CPUs: 64-bit division is a library call
#endif

// The triangle-wide part, as plane_frame but 32-bit, with the divisor built once.
struct plane_frame32 {
    std::int32_t e1x, e1y, e2x, e2y;  // b - a, c - a in subpixels
    bool negative;                    // the true area2 is negative: numerators change sign
    std::int32_t ox, oy;              // reference pixel centre minus a, in (-S/2, S/2]
    std::int32_t rx, ry;              // reference pixel (holds vertex a)
    int sub_bits;
    divisor_u31 area;                 // |area2| > 0
};

[[nodiscard]] constexpr plane_frame32 make_plane_frame32(std::int32_t ax, std::int32_t ay, std::int32_t bx,
                                                         std::int32_t by, std::int32_t cx, std::int32_t cy,
                                                         std::int32_t area2, int sub_bits) {
    const std::int32_t s = std::int32_t(1) << sub_bits;
    const std::int32_t rx = ax >> sub_bits, ry = ay >> sub_bits;
    const std::uint32_t a = area2 < 0 ? 0u - static_cast<std::uint32_t>(area2) : static_cast<std::uint32_t>(area2);
    return {bx - ax, by - ay, cx - ax, cy - ay, area2 < 0, rx * s + s / 2 - ax, ry * s + s / 2 - ay, rx, ry,
            sub_bits, divisor_u31(a)};
}

// Plane of an attribute with vertex values va, vb, vc (|v| < 2^16 apart), plus `bias` (raw) on the base.
[[nodiscard]] constexpr plane make_plane32(const plane_frame32& f, std::int32_t va, std::int32_t vb, std::int32_t vc,
                                           std::int32_t bias) {
    const std::int32_t d1 = vb - va, d2 = vc - va;
    std::int32_t num_x = d1 * f.e2y - d2 * f.e1y, num_y = d2 * f.e1x - d1 * f.e2x;
    if (f.negative) {
        num_x = -num_x;
        num_y = -num_y;
    }
    const int k = 16 + f.sub_bits;
    const auto qx = f.area.floor_divmod(num_x), qy = f.area.floor_divmod(num_y);
    const auto u = [](std::int32_t v) { return static_cast<std::uint32_t>(v); };  // modulo 2^32 from here
    plane p{};
    p.step_x = (u(qx.q) << k) + f.area.half_up_frac(u(qx.r), k);
    p.step_y = (u(qy.q) << k) + f.area.half_up_frac(u(qy.r), k);
    const auto qs = f.area.floor_divmod(qx.r * f.ox + qy.r * f.oy);
    const std::uint32_t whole = u(qx.q) * u(f.ox) + u(qy.q) * u(f.oy) + u(qs.q);
    const std::uint32_t frac = (whole << 16) + f.area.half_up_frac(u(qs.r), 16);
    p.base = (u(va) << 16) + frac + u(bias);
    p.rx = f.rx;
    p.ry = f.ry;
    return p;
}

// make_plane_fast: a varying's plane from one reciprocal product per coefficient, without the exact
// rounding (raster_config::exact_varyings = false). With v, b the divisor's multiplier and bit length
// (v > 2^(31+b) / A - 2, A < 2^b) and the true per-pixel step T = num * 2^(16+N) / A (16 fraction bits):
//     G = round(|num| * v / 2^(15+b-N)) with num's sign        (round half up on the magnitude)
//     step = G,  base = A_a * 2^16 + round((G_x*ox + G_y*oy) / 2^N)      (modulo 2^32)
// |num| * v / 2^(15+b-N) falls short of |T| by less than |T| * 2^-30, and G is used only when
// |G| < 2^(31-N) (else false: the caller sets the plane up exactly with make_plane32), so
// |G - T| < 1/2 + 2^(1-N) + 2^-29 <= 0.626 (N >= 4) and the base is within 1/2 + 0.626 (|ox|, |oy|
// <= 2^(N-1)): at a pixel d = |x - rx| + |y - ry| steps from the reference pixel the value is within
// 1.126 + 0.626 d LSB of 2^-16 of the exact plane (exact: 0.5 (1 + d)). Every product fits:
// |G_x*ox| + |G_y*oy| <= 2^31 - 2^N. The guard fails only for steps of 2^(15-N) units a pixel or
// more (2048 at N = 4: 16 colour levels of an 8.7 intensity, 1/8 of a q2_14 normal).
// tests/raster/test_planes.cpp: the bound on random and steep triangles through the rasterizer and
// on 50,000 planes directly (FastPlanesWithinTheirBound; measured worst over 8 seeds: step 0.53, base 0.99 LSB).
// Cost on the Cortex-M0: one 32x32->64 product (16-bit halves) per coefficient, two per plane,
// shifts and compares, no division.
[[nodiscard, gnu::always_inline]] inline bool fast_step(const divisor_u31& area, std::int32_t num, int sub_bits,
                                                        std::int32_t& g) {
    const std::uint32_t mag = num < 0 ? 0u - static_cast<std::uint32_t>(num) : static_cast<std::uint32_t>(num);
    const u64_words p = mul_32x32(mag, area.multiplier());
    const int sh = 14 + area.bits() - sub_bits;  // s - 1, s = 15 + b - N: one more bit for the rounding
    std::uint32_t q;
    if (sh >= 32) {
        q = p.hi >> (sh - 32);
    } else {
        if ((p.hi >> sh) != 0) return false;
        q = (p.hi << (32 - sh)) | (p.lo >> sh);
    }
    if (q >= (std::uint32_t(2) << (31 - sub_bits)) - 1u) return false;  // |G| < 2^(31-N) after rounding
    const std::uint32_t m = (q + 1u) >> 1;
    g = num < 0 ? -static_cast<std::int32_t>(m) : static_cast<std::int32_t>(m);
    return true;
}

[[nodiscard]] inline bool make_plane_fast(const plane_frame32& f, std::int32_t va, std::int32_t vb, std::int32_t vc,
                                          plane& p) {
    const std::int32_t d1 = vb - va, d2 = vc - va;
    std::int32_t num_x = d1 * f.e2y - d2 * f.e1y, num_y = d2 * f.e1x - d1 * f.e2x;
    if (f.negative) {
        num_x = -num_x;
        num_y = -num_y;
    }
    std::int32_t gx = 0, gy = 0;
    if (!fast_step(f.area, num_x, f.sub_bits, gx) || !fast_step(f.area, num_y, f.sub_bits, gy)) return false;
    const std::int32_t x = gx * f.ox + gy * f.oy;  // |x| <= 2^31 - 2^N
    const std::int32_t frac = (x + (std::int32_t(1) << (f.sub_bits - 1))) >> f.sub_bits;  // arithmetic shift
    p.step_x = static_cast<std::uint32_t>(gx);
    p.step_y = static_cast<std::uint32_t>(gy);
    p.base = (static_cast<std::uint32_t>(va) << 16) + static_cast<std::uint32_t>(frac);
    p.rx = f.rx;
    p.ry = f.ry;
    return true;
}

} // namespace q3d::detail
