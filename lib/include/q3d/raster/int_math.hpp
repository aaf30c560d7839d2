// q3d/raster/int_math.hpp - exact 64-bit integer helpers for triangle setup (per triangle, never per pixel).
//
// All take a positive divisor and operands whose magnitude stays below 2^62, so nothing overflows.
#pragma once
#include <cstdint>

namespace q3d::detail {

// floor(n / d) for d > 0. Exact; operands that fit 32 bits take a 32-bit division (on a Cortex-M a
// hardware or short library divide instead of the long 64-bit routine).
[[nodiscard]] constexpr std::int64_t floor_div(std::int64_t n, std::int64_t d) {
    if (n >= -0x7FFFFFFF && n <= 0x7FFFFFFF && d <= 0x7FFFFFFF) {
        const std::int32_t n32 = static_cast<std::int32_t>(n), d32 = static_cast<std::int32_t>(d);
        std::int32_t q = n32 / d32;
        if ((n32 % d32) != 0 && n32 < 0) --q;
        return q;
    }
    std::int64_t q = n / d;
    if ((n % d) != 0 && n < 0) --q;
    return q;
}

// ceil(n / d) for d > 0.
[[nodiscard]] constexpr std::int64_t ceil_div(std::int64_t n, std::int64_t d) { return -floor_div(-n, d); }

// n / d rounded to nearest, ties toward +infinity, for d > 0.
[[nodiscard]] constexpr std::int64_t round_div(std::int64_t n, std::int64_t d) { return floor_div(n + d / 2, d); }

// The low 32 bits of v (two's complement), as uint32: the modular image used by span arithmetic.
[[nodiscard]] constexpr std::uint32_t low32(std::int64_t v) {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(v));
}

// A uint32 bit pattern read as int32 without implementation-defined conversion.
[[nodiscard]] constexpr std::int32_t as_int32(std::uint32_t u) {
    return (u & 0x80000000u) ? -static_cast<std::int32_t>(~u) - 1 : static_cast<std::int32_t>(u);
}

[[nodiscard]] constexpr std::int64_t max64(std::int64_t a, std::int64_t b) { return a > b ? a : b; }
[[nodiscard]] constexpr std::int64_t min64(std::int64_t a, std::int64_t b) { return a < b ? a : b; }
[[nodiscard]] constexpr std::int64_t abs64(std::int64_t v) { return v < 0 ? -v : v; }

} // namespace q3d::detail
