// q3d/math/normalize.hpp - unit vectors in the normal format (q2_14, see normal.hpp).
//
// normalize_n(x, y, z)   PER-PIXEL, 32-bit operations only (3 squares, rsqrt32, 3 16x16->32
//   products, shifts). Inputs: q2_14-scaled components (any common scale: only the direction
//   matters) with |c| <= 32767; values outside are saturated to +-32767 first. Output: the q2_14 unit
//   vector c * 16384 / |c|, each component rounded to nearest; never outside [-16384, 16384]
//   (rsqrt32's bound: see unit_component, no clamp needed).
//   Error per component against the exact double result (tests/math, q3d_math_report): measured
//   0.754 LSB (analytic bound 0.88: rsqrt32's 2^-15.40 relative plus the final rounding), so never
//   more than 1 LSB from the correctly rounded value. Short vectors keep their direction as long as
//   any component is non-zero (the input integers define it exactly; (1, 0, 0) gives
//   (16384, 0, 0)); the zero vector gives normal_default = (0, 0, 16384). No UB for any input.
// normalize(v) / normalize_16(v)   SETUP (64-bit): any vec3_16 (q16_16 raws, INT32_MIN included) to a
//   q2_14 / q16_16 unit vector, rounded to nearest; measured error 0.500 LSB (10^6 random vectors,
//   INT32_MIN included). The zero vector gives (0, 0, 1).
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/math/bits.hpp"
#include "q3d/math/clamp.hpp"
#include "q3d/math/isqrt.hpp"
#include "q3d/math/recip.hpp"
#include "q3d/math/rsqrt.hpp"
#include "q3d/normal.hpp"
#include "q3d/vec.hpp"

namespace q3d {

namespace detail {
// A unit vector's q2_14 components widened to int32 (each in [-16384, 16384]): what the per-pixel
// code computes with, so no sign extension or int16 load sits between the normalisation and the dot
// products.
struct unit_i32 {
    std::int32_t x, y, z;
};

// c * 2^14 * m * 2^-shift, rounded to nearest (ties up); |c| <= 32767, shift in [15, 31], and
// (c, r) from a vector whose sum of squares S >= c^2 with r = rsqrt32(S). Rounding as
// ((p >> (s - 1)) + 1) >> 1 = floor(p / 2^s) + the bit below the cut: p + 1 cannot overflow
// (|p| <= 32767 * 65535 < 2^31 - 1 even for s = 1).
// Range without a clamp: m * 2^-shift is within 0.755 LSB of m (rsqrt32's asserted bound, measured
// 0.754; relative 0.755 / 2^15 < 2^-15.40, every uint32 S: rsqrt.hpp) of 1 / sqrt(S), and
// |c| <= sqrt(S), so |c * 2^14 * m * 2^-shift| <= 16384 * (1 + 2^-15.40) < 16384.38, which rounds
// into [-16384, 16384]. The clamp the result used to pass through never acted (tests/math:
// NormalizeN.ComponentNeedsNoClamp, every axis vector and a seeded sweep against the clamped form).
[[nodiscard]] Q3D_MATH_HOT constexpr std::int32_t unit_component(std::int32_t c, scaled_u16 r) {
    const int s1 = r.shift - 15;                                // s - 1 = 0..16
    const std::int32_t p = c * static_cast<std::int32_t>(r.m);  // |p| < 2^31
    return ((p >> s1) + 1) >> 1;                                // rounded, no overflow, |.| <= 16384
}

// normalize_n of components already within +-32767 as int32 components, forced inline
// (Q3D_MATH_HOT): the per-pixel evaluation's copy (shade/evaluate.hpp's unit_of), which knows when
// normalize_n's input clamp cannot act.
[[nodiscard]] Q3D_MATH_HOT unit_i32 normalize_n_i32(std::int32_t x, std::int32_t y, std::int32_t z) {
    // Each square < 2^30, so the sum < 3 * 2^30 fits uint32.
    const std::uint32_t s = static_cast<std::uint32_t>(x * x) + static_cast<std::uint32_t>(y * y) +
                            static_cast<std::uint32_t>(z * z);
    if (s == 0) return {0, 0, 16384};  // normal_default
    const scaled_u16 r = rsqrt32_inline(s);
    return {unit_component(x, r), unit_component(y, r), unit_component(z, r)};
}

[[nodiscard]] constexpr vec3_n to_vec3_n(unit_i32 u) {
    return {q2_14::from_raw(static_cast<std::int16_t>(u.x)), q2_14::from_raw(static_cast<std::int16_t>(u.y)),
            q2_14::from_raw(static_cast<std::int16_t>(u.z))};
}

[[nodiscard]] Q3D_MATH_HOT vec3_n normalize_n_unclamped(std::int32_t x, std::int32_t y, std::int32_t z) {
    return to_vec3_n(normalize_n_i32(x, y, z));
}
} // namespace detail

[[nodiscard]] inline vec3_n normalize_n(std::int32_t x, std::int32_t y, std::int32_t z) {
    return detail::normalize_n_unclamped(clamp_i32(x, -32767, 32767), clamp_i32(y, -32767, 32767),
                                         clamp_i32(z, -32767, 32767));
}

namespace detail {
// v scaled by a power of two so that the largest |component| lies in [2^29, 2^30), as int64 values.
// Returns false for the zero vector.
[[nodiscard]] constexpr bool prescale(vec3_16 v, std::int64_t out[3]) {
    const std::int64_t c[3] = {v.x.raw(), v.y.raw(), v.z.raw()};
    std::uint64_t mx = 0;
    for (std::int64_t e : c) {
        const std::uint64_t a = e < 0 ? std::uint64_t(-e) : std::uint64_t(e);
        mx = a > mx ? a : mx;
    }
    if (mx == 0) return false;
    const int sh = clz32(static_cast<std::uint32_t>(mx)) - 2;  // mx <= 2^31 fits uint32
    for (int i = 0; i < 3; ++i) out[i] = sh >= 0 ? c[i] * (std::int64_t(1) << sh) : (c[i] >> -sh);
    return true;
}

// Unit vector with `frac` fraction bits per component, rounded to nearest; 64-bit setup code.
[[nodiscard]] constexpr bool unit_exact(vec3_16 v, int frac, std::int64_t out[3]) {
    std::int64_t c[3] = {0, 0, 0};
    if (!prescale(v, c)) return false;
    const std::uint64_t s = std::uint64_t(c[0] * c[0]) + std::uint64_t(c[1] * c[1]) + std::uint64_t(c[2] * c[2]);
    const std::int64_t len = isqrt64(s);  // >= 2^29
    for (int i = 0; i < 3; ++i) out[i] = div_round_s64(c[i] * (std::int64_t(1) << frac), len);
    return true;
}
} // namespace detail

// Setup-grade normalisation to q2_14 (see the header comment).
[[nodiscard]] constexpr vec3_n normalize(vec3_16 v) {
    std::int64_t u[3] = {0, 0, 0};
    if (!detail::unit_exact(v, 14, u)) return normal_default;
    auto n = [](std::int64_t c) { return q2_14::from_raw(static_cast<std::int16_t>(c)); };
    return {n(u[0]), n(u[1]), n(u[2])};
}

// Setup-grade normalisation to q16_16 (see the header comment); used by orthonormalize().
[[nodiscard]] constexpr vec3_16 normalize_16(vec3_16 v) {
    std::int64_t u[3] = {0, 0, 0};
    if (!detail::unit_exact(v, 16, u)) return {q16_16::from_raw(0), q16_16::from_raw(0), q16_16::one()};
    auto n = [](std::int64_t c) { return q16_16::from_raw(static_cast<std::int32_t>(c)); };
    return {n(u[0]), n(u[1]), n(u[2])};
}

} // namespace q3d
