// q3d/math/clamp.hpp - clamps and saturations, branch-light (compilers emit conditional moves or
// selects), constexpr, 32-bit operations only: per-pixel safe. Exact: no rounding, no error.
#pragma once
#include <cstdint>

namespace q3d {

// v limited to [lo, hi]. Requires lo <= hi (if not, the result is hi: still defined).
[[nodiscard]] constexpr std::int32_t clamp_i32(std::int32_t v, std::int32_t lo, std::int32_t hi) {
    const std::int32_t a = v < lo ? lo : v;
    return a > hi ? hi : a;
}

[[nodiscard]] constexpr std::uint32_t clamp_u32(std::uint32_t v, std::uint32_t lo, std::uint32_t hi) {
    const std::uint32_t a = v < lo ? lo : v;
    return a > hi ? hi : a;
}

[[nodiscard]] constexpr std::int32_t min_i32(std::int32_t a, std::int32_t b) { return a < b ? a : b; }
[[nodiscard]] constexpr std::int32_t max_i32(std::int32_t a, std::int32_t b) { return a > b ? a : b; }
[[nodiscard]] constexpr std::uint32_t min_u32(std::uint32_t a, std::uint32_t b) { return a < b ? a : b; }
[[nodiscard]] constexpr std::uint32_t max_u32(std::uint32_t a, std::uint32_t b) { return a > b ? a : b; }

// v limited to [0, 255].
[[nodiscard]] constexpr std::uint8_t saturate_u8(std::int32_t v) {
    return static_cast<std::uint8_t>(clamp_i32(v, 0, 255));
}

// v limited to [0, 65535].
[[nodiscard]] constexpr std::uint16_t saturate_u16(std::int32_t v) {
    return static_cast<std::uint16_t>(clamp_i32(v, 0, 65535));
}

// v limited to [-32768, 32767].
[[nodiscard]] constexpr std::int16_t saturate_i16(std::int32_t v) {
    return static_cast<std::int16_t>(clamp_i32(v, -32768, 32767));
}

// v limited to [0, 32768]: the unsigned 1.15 "unit" range of pow.hpp (32768 = 1.0).
[[nodiscard]] constexpr std::uint32_t saturate_unit15(std::int32_t v) {
    return static_cast<std::uint32_t>(clamp_i32(v, 0, 32768));
}

// |v| as unsigned, exact for INT32_MIN too (2^31).
[[nodiscard]] constexpr std::uint32_t abs_u32(std::int32_t v) {
    const std::uint32_t u = static_cast<std::uint32_t>(v);
    return v < 0 ? 0u - u : u;
}

} // namespace q3d
