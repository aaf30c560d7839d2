// q3d/math/rsqrt.hpp - reciprocal square root: a table of lines, 32-bit operations only.
//
// rsqrt32(x): 1/sqrt(x) for any uint32 x as a scaled_u16 {m, shift}: 1/sqrt(x) ~= m * 2^-shift,
//   m in [2^15, 2^16), shift in [15, 31].
// Method: shift x left by an even amount 2j so that u = x * 4^j lies in [2^30, 2^32) (U = u / 2^30 in
//   [1, 4)); split [1, 2) into 128 intervals of width 1/128 and [2, 4) into 128 of width 1/64 (the
//   index is the 7 bits after the leading one, plus 128 for U >= 2); on each, 2^20 / sqrt(U) is approximated by its minimax line, one table word per
//   interval (rsqrt_lines), evaluated at U from the 16 bits below the index with one 16x12-bit
//   product; the result is rounded to 16 bits (Q.16, then renormalised so m < 2^16). The line is what
//   a Newton step from the interval's midpoint computes (y0 (3 - U y0^2) / 2 is linear in U once y0 is
//   fixed), without the four products that form U y0^2.
// Error |m - 2^shift / sqrt(x)|: at most 0.754 LSB of m over EVERY uint32 x (relative error
//   < 2^-15.40). The parts, derived: the line's f'' h^2 / 16 <= 0.1875 (h = 1/128 at U = 1), the
//   roundings of A_i and B_i and the product's floor 1/32 each, the final rounding 0.5 (0.78 in all;
//   the worst input measures 0.754). The
//   approximation is a function of (interval, 16-bit position) and the true value is monotone in the
//   bits below them, so tests/math checks every pair at both ends of those bits (every uint32 in
//   effect), and q3d_math_report --exhaustive32 measures every x. Even powers of two are exact.
//   rsqrt32(0) is defined as rsqrt32(1) (1.0).
// Cost: per-pixel safe: one CLZ (without a CLZ instruction and for x >= 2^28, as the per-pixel
//   normalisation's sums of squares are, a comparison instead), one table read, one 32-bit multiply,
//   shifts and adds. detail::rsqrt32_inline is the same function forced inline, for the per-pixel
//   normalisation.
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/math/bits.hpp"
#include "q3d/math/scaled.hpp"

namespace q3d {

namespace detail {
// rsqrt_lines[i] = (A_i << 12) | B_i: the line A_i - B_i * r / 2^16 over interval i (r in [0, 2^16),
// its position in 2^-16 of the interval), in 2^-20 units of 1/sqrt(U). For the interval [U_a, U_b)
// (U_a = 1 + i / 128 for i < 128, 2 + (i - 128) / 64 for i >= 128) and f(U) = 2^20 / sqrt(U): the
// secant slope s = (f(U_b) - f(U_a)) / (U_b - U_a), its tangent point U_t = (-s / 2^19)^(-2/3), the
// secant's excess there d = f(U_a) + s (U_t - U_a) - f(U_t); then A_i = round(f(U_a) - d / 2 - 1/2)
// (the minimax line, less half a unit for the floor of the product) and B_i = round(-s (U_b - U_a)).
// A_i < 2^20, B_i < 2^12.
extern const std::uint32_t rsqrt_lines[256];

// rsqrt32's even normalising shift clz32(x) & ~1 for an x >= 2^28 (clz 0..3) without CLZ.
[[nodiscard]] Q3D_MATH_HOT constexpr int rsqrt_shift_top(std::uint32_t x) { return x < (1u << 30) ? 2 : 0; }

// rsqrt32 itself, forced inline (the per-pixel normalisation calls it; Q3D_MATH_HOT, bits.hpp).
[[nodiscard]] Q3D_MATH_HOT scaled_u16 rsqrt32_inline(std::uint32_t x) {
    x |= static_cast<std::uint32_t>(x == 0);
    // clz32(x) & ~1 (even); x >= 2^28 has clz 0..3: one comparison, no CLZ (bits.hpp).
    const int k = !clz_instruction && x >= (1u << 28) ? rsqrt_shift_top(x) : (clz32(x) & ~1);
    const std::uint32_t u = x << k;              // U = u / 2^30 in [1, 4)
    const std::uint32_t hi = u >> 31;            // 1 when U >= 2
    // t = u >> (7 + hi) is 1, the 7 index bits and the 16 bits of the position r; the index is
    // t >> 16 - 128, plus 128 for U >= 2.
    const std::uint32_t t = u >> (7 + hi);
    const std::uint32_t w = rsqrt_lines[(t >> 16) + (hi << 7) - 128u];
    // 2^20 / sqrt(U) on the line, in [2^19, 2^20]: B * r < 2^28.
    const std::uint32_t y = (w >> 12) - (((w & 0xFFFu) * (t & 0xFFFFu)) >> 16);
    std::uint32_t m = (y + 8u) >> 4;  // in [2^15, 2^16]
    const std::uint32_t carry = m >> 16;
    m >>= carry;
    // 1/sqrt(x) = (m / 2^16) * 2^(k/2 - 15).
    return {m, 31 - (k >> 1) - static_cast<int>(carry)};
}
} // namespace detail

[[nodiscard]] inline scaled_u16 rsqrt32(std::uint32_t x) { return detail::rsqrt32_inline(x); }

} // namespace q3d
