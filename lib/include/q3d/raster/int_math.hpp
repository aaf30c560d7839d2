// q3d/raster/int_math.hpp - small integer helpers of the triangle setup (per triangle, never per pixel):
// the modular 32-bit views of a 64-bit value and 64-bit min/max/abs. The divisions (floor_div,
// ceil_div, round_half_up_div) are math/intdiv.hpp's, included here for the rasterizer's files.
#pragma once
#include <cstdint>

#include "q3d/math/intdiv.hpp"

namespace q3d::detail {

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
