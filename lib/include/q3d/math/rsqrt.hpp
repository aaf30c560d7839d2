// q3d/math/rsqrt.hpp - reciprocal square root: table + one Newton step, 32-bit operations only.
//
// rsqrt32(x): 1/sqrt(x) for any uint32 x as a scaled_u16 {m, shift}: 1/sqrt(x) ~= m * 2^-shift,
//   m in [2^15, 2^16), shift in [15, 31].
// Method: shift x left by an even amount 2j so that u = x * 4^j lies in [2^30, 2^32) (U = u / 2^30 in
//   [1, 4)); a 256-entry table holds 1/sqrt(U) at the midpoints of 128 intervals of [1, 2) and 128 of
//   [2, 4) (relative error <= 2^-9 each, so the index is the 7 bits after the leading one); one
//   Newton step y += y * (1 - U*y^2) / 2 computed from four 16x16->32 products keeps ~2^-17 relative
//   error; the result is rounded to 16 bits (Q.16, then renormalised so m < 2^16).
// Error |m - 2^shift / sqrt(x)|: at most 0.874 LSB of m over EVERY uint32 x (q3d_math_report
//   --exhaustive32; relative error < 2^-15.19), never more than 1 LSB from the correctly rounded
//   mantissa. tests/math asserts it over every x in [1, 2^17], every 16-bit mantissa << 16 and a
//   10^6 random sweep. Even powers of two are exact. rsqrt32(0) is defined as rsqrt32(1) (1.0).
// Cost: per-pixel safe: one CLZ (without a CLZ instruction and for x >= 2^28, as the per-pixel
//   normalisation's sums of squares are, a comparison instead), one table read, 6 16x16->32 multiplies, shifts and adds.
//   detail::rsqrt32_inline is the same function forced inline, for the per-pixel normalisation.
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/math/bits.hpp"
#include "q3d/math/scaled.hpp"

namespace q3d {

namespace detail {
// rsqrt_table[i] = round(2^16 / sqrt(U_i)): U_i = 1 + (i + 0.5) / 128 for i < 128,
// U_i = 2 + (i - 128 + 0.5) / 64 for i >= 128. All in (32768, 65536).
extern const std::uint16_t rsqrt_table[256];
} // namespace detail

namespace detail {
// rsqrt32's even normalising shift clz32(x) & ~1 for an x >= 2^28 (clz 0..3) without CLZ.
[[nodiscard]] Q3D_MATH_HOT constexpr int rsqrt_shift_top(std::uint32_t x) { return x < (1u << 30) ? 2 : 0; }

// rsqrt32 itself, forced inline (the per-pixel normalisation calls it; Q3D_MATH_HOT, bits.hpp).
[[nodiscard]] Q3D_MATH_HOT scaled_u16 rsqrt32_inline(std::uint32_t x) {
    x |= static_cast<std::uint32_t>(x == 0);
    // clz32(x) & ~1 (even); x >= 2^28 has clz 0..3: one comparison, no CLZ (bits.hpp).
    const int k = !clz_instruction && x >= (1u << 28) ? rsqrt_shift_top(x) : (clz32(x) & ~1);
    const std::uint32_t u = x << k;              // U = u / 2^30 in [1, 4)
    const std::uint32_t hi = u >> 31;            // 1 when U >= 2
    // The 7 bits after the leading one, plus 128 for U >= 2: u >> (23 + hi) is 128 + those bits (its
    // top bit is the leading one), so the index is that - 128 + 128 * hi.
    const std::uint32_t idx = (u >> (23 + hi)) + (hi << 7) - 128u;
    const std::uint32_t y0 = rsqrt_table[idx];  // y0 / 2^16
    // U * y0 in Q.30 (~sqrt(U), < 2^31): u * y0 / 2^16 from two 16x16 products.
    const std::uint32_t uy = (u >> 16) * y0 + (((u & 0xFFFFu) * y0) >> 16);
    // U * y0^2 in Q.30 (~1): uy * y0 / 2^16, again split in halves.
    const std::uint32_t uyy = (uy >> 16) * y0 + (((uy & 0xFFFFu) * y0) >> 16);
    // e = (1 - U * y0^2) * 2^30, small: |e| <~ 2^22.
    const std::int32_t e = wrap_to<std::int32_t>(0x40000000u - uyy);
    // y1 = y0 + y0 * e / 2^31, with 8 extra fraction bits (Q.24), then rounded to Q.16.
    const std::int32_t y0s = static_cast<std::int32_t>(y0);
    const std::int32_t y1 = (y0s << 8) + ((y0s * (e >> 8)) >> 15);
    std::uint32_t m = static_cast<std::uint32_t>((y1 + 128) >> 8);  // in [2^15, 2^16]
    const std::uint32_t carry = m >> 16;
    m >>= carry;
    // 1/sqrt(x) = (m / 2^16) * 2^(k/2 - 15).
    return {m, 31 - (k >> 1) - static_cast<int>(carry)};
}
} // namespace detail

[[nodiscard]] inline scaled_u16 rsqrt32(std::uint32_t x) { return detail::rsqrt32_inline(x); }

} // namespace q3d
