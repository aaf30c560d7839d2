// q3d/math/recip.hpp - reciprocals: a 32-bit-only table + Newton one, and exact 64-bit divisions.
//
// recip32(d): 1/d for any uint32 d as a scaled_u16 {m, shift}: 1/d ~= m * 2^-shift, m in [2^15, 2^16),
//   shift in [15, 47]. Method: normalise d to D = d * 2^k / 2^31 in [1, 2), read a 256-entry table of
//   1/D at the interval midpoints (relative error <= 2^-9), one Newton step y += y * (1 - D*y) with
//   16x16->32 multiplies only (relative error ~2^-18), round to 16 bits. Error |m - 2^shift / d|:
//   at most 0.749 LSB of m over EVERY uint32 d (q3d_math_report --exhaustive32), never more than
//   1 LSB from the correctly rounded mantissa; tests/math asserts it over every d in [1, 2^17],
//   every 16-bit mantissa << 16 and 10^6 random d. Powers of two are exact. recip32(0) is defined as recip32(1) (1.0):
//   callers that can see 0 check it themselves. Cost: per-pixel safe (32-bit ops, one CLZ).
// recip_q16_16(x): 1/x in q16_16, from recip32; measured error <= 1.05 LSB where |1/x| <= 1.0 and
//   <= 1.05 * 2^-16 relative above; saturated to max()/min() when |1/x| >= 32768 (|raw| <= 2),
//   max() for x == 0. 32-bit ops.
// div_round_s64(n, d), div_floor_s64(n, d): exact 64-bit division rounded to nearest (ties away from
//   zero) / toward -infinity. d == 0 gives INT64_MAX for n > 0, INT64_MIN for n < 0 and 0 for
//   n == 0; INT64_MIN / -1 saturates to INT64_MAX. Setup only (64-bit divide).
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/math/bits.hpp"
#include "q3d/math/scaled.hpp"

namespace q3d {

namespace detail {
// recip_table[i] = round(2^16 / (1 + (i + 0.5) / 256)), i = 0..255: all in (32768, 65536).
extern const std::uint16_t recip_table[256];
} // namespace detail

[[nodiscard]] inline scaled_u16 recip32(std::uint32_t d) {
    d |= static_cast<std::uint32_t>(d == 0);
    const int k = clz32(d);
    const std::uint32_t u = d << k;                                  // D = u / 2^31 in [1, 2)
    const std::uint32_t y0 = detail::recip_table[(u >> 23) & 0xFFu];  // y0 = y0 / 2^16
    // D * y0 in 1.31: u * y0 / 2^16 from two 16x16 products (the low half keeps D's low bits).
    const std::uint32_t dy = (u >> 16) * y0 + (((u & 0xFFFFu) * y0) >> 16);
    // e = (1 - D * y0) * 2^31, small: |e| <~ 2^22.
    const std::int32_t e = detail::wrap_to<std::int32_t>(0x80000000u - dy);
    // y1 = y0 + y0 * e / 2^31, kept with 8 extra fraction bits (Q.24), then rounded to Q.16.
    const std::int32_t y0s = static_cast<std::int32_t>(y0);
    const std::int32_t y1 = (y0s << 8) + ((y0s * (e >> 8)) >> 15);
    std::uint32_t m = static_cast<std::uint32_t>((y1 + 128) >> 8);  // in [2^15, 2^16]
    const std::uint32_t carry = m >> 16;                            // m == 2^16: renormalise
    m >>= carry;
    return {m, 47 - k - static_cast<int>(carry)};
}

// 1/x in q16_16 (see above). 32-bit operations only.
[[nodiscard]] inline q16_16 recip_q16_16(q16_16 x) {
    const std::int32_t r = x.raw();
    if (r == 0) return q16_16::max();
    const std::uint32_t a = r < 0 ? 0u - static_cast<std::uint32_t>(r) : static_cast<std::uint32_t>(r);
    const scaled_u16 v = recip32(a);
    // raw result = 2^32 / a = m * 2^(32 - shift).
    std::int32_t mag;
    if (v.shift <= 16) {
        mag = INT32_MAX;  // >= 2^31: saturate
    } else if (v.shift <= 32) {
        mag = static_cast<std::int32_t>(v.m << (32 - v.shift));
    } else {
        const int s = v.shift - 32;  // 1..15
        mag = static_cast<std::int32_t>((v.m + (1u << (s - 1))) >> s);
    }
    return q16_16::from_raw(r < 0 ? -mag : mag);
}

// n / d rounded to nearest, ties away from zero; see the header comment for d == 0 and overflow.
[[nodiscard]] constexpr std::int64_t div_round_s64(std::int64_t n, std::int64_t d) {
    if (d == 0) return n > 0 ? INT64_MAX : (n < 0 ? INT64_MIN : 0);
    const bool neg = (n < 0) != (d < 0);
    const std::uint64_t un = n < 0 ? 0u - static_cast<std::uint64_t>(n) : static_cast<std::uint64_t>(n);
    const std::uint64_t ud = d < 0 ? 0u - static_cast<std::uint64_t>(d) : static_cast<std::uint64_t>(d);
    std::uint64_t q = un / ud;
    const std::uint64_t rem = un % ud;
    if (rem >= ud - rem) ++q;  // 2 * rem >= ud, without overflow
    if (!neg) return q > std::uint64_t(INT64_MAX) ? INT64_MAX : static_cast<std::int64_t>(q);
    return detail::wrap_to<std::int64_t>(0u - q);  // q <= 2^63 here
}

// floor(n / d); see the header comment for d == 0 and overflow.
[[nodiscard]] constexpr std::int64_t div_floor_s64(std::int64_t n, std::int64_t d) {
    if (d == 0) return n > 0 ? INT64_MAX : (n < 0 ? INT64_MIN : 0);
    const bool neg = (n < 0) != (d < 0);
    const std::uint64_t un = n < 0 ? 0u - static_cast<std::uint64_t>(n) : static_cast<std::uint64_t>(n);
    const std::uint64_t ud = d < 0 ? 0u - static_cast<std::uint64_t>(d) : static_cast<std::uint64_t>(d);
    std::uint64_t q = un / ud;
    if (!neg) return q > std::uint64_t(INT64_MAX) ? INT64_MAX : static_cast<std::int64_t>(q);
    if (un % ud != 0) ++q;  // toward -infinity; q stays <= 2^63
    return detail::wrap_to<std::int64_t>(0u - q);
}

} // namespace q3d
