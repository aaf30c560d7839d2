// q3d/math/scaled.hpp - a positive value as a 16-bit mantissa and a power-of-two scale.
//
// value = m * 2^-shift with m in [2^15, 2^16) (so m fits a uint16 and x * m fits int32 for any
// |x| < 2^15): what recip32() and rsqrt32() return, so per-pixel callers apply them with one
// 16x16->32 multiply and one shift. shift may exceed 31 (the reciprocal of a large value);
// apply_scaled() handles every shift without undefined behaviour.
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"

namespace q3d {

struct scaled_u16 {
    std::uint32_t m;  // mantissa, in [2^15, 2^16)
    int shift;        // value = m / 2^shift
};

// round(x * value) for |x| < 2^15 (so x * m fits int32): x * m rounded to nearest, ties toward
// +infinity, by `shift`. shift >= 32 gives 0 (|x * value| < 1/2 there); shift <= 0 shifts left,
// wrapping modulo 2^32 (recip32 / rsqrt32 never return one). 32-bit operations only: per-pixel safe.
[[nodiscard]] constexpr std::int32_t apply_scaled(std::int32_t x, scaled_u16 v) {
    const std::int32_t p = x * static_cast<std::int32_t>(v.m);
    if (v.shift >= 32) return 0;
    if (v.shift <= 0) return detail::wrap_to<std::int32_t>(static_cast<std::uint32_t>(p) << ((-v.shift) & 31));
    // floor(p / 2^s) plus the bit just below the cut: round half up without the overflow of p + half.
    return (p >> v.shift) + ((p >> (v.shift - 1)) & 1);
}

} // namespace q3d
