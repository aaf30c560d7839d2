// q3d/math/trig.hpp - sine and cosine of a binary angle (a full turn = 65536, uint16 wraps).
//
// Method: a quarter-wave table of sin at 257 points (every 64 angle units), stored as Q.30 in
//   uint32, interpolated linearly (32-bit products: diff < 2^23 times a 6-bit fraction), mirrored
//   into the other quadrants, then rounded to the output format (ties away from zero, so
//   sin(-a) == -sin(a) exactly). Exact at 0 and every quarter turn (0, +-1.0).
// sin_q2_14 / cos_q2_14: q2_14 (1.0 = 16384). Error over all 65536 angles (exhaustive test,
//   q3d_math_report): 0.573 LSB against sin * 16384, so at most 1 from the rounded value.
// sin_q16_16 / cos_q16_16: q16_16 (1.0 = 65536), same method; 0.806 LSB over all angles.
// cos(a) = sin(a + 16384). Cost: per-pixel safe (32-bit ops, one multiply, two table reads).
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"

namespace q3d {

inline constexpr std::uint32_t angle_full_turn = 65536;
inline constexpr std::uint16_t angle_quarter_turn = 16384;

namespace detail {
// sin_table_q30[i] = round(sin(i * pi / 512) * 2^30), i = 0..256 (0 .. a quarter turn).
extern const std::uint32_t sin_table_q30[257];

// |sin(angle)| in Q.30 and its sign; 32-bit operations only.
struct sin_q30_t {
    std::uint32_t mag;
    bool negative;
};

[[nodiscard]] inline sin_q30_t sin_q30(std::uint16_t angle) {
    const std::uint32_t quadrant = angle >> 14;
    std::uint32_t pos = angle & 0x3FFFu;
    if (quadrant & 1u) pos = 16384u - pos;               // mirror: 0..16384
    const std::uint32_t idx = (pos >> 6) < 255u ? (pos >> 6) : 255u;  // pos 16384 uses the last interval
    const std::uint32_t frac = pos - (idx << 6);          // 0..64
    const std::uint32_t a = sin_table_q30[idx], b = sin_table_q30[idx + 1];
    const std::uint32_t mag = a + (((b - a) * frac + 32u) >> 6);
    return {mag, quadrant >= 2u};
}

[[nodiscard]] inline std::int32_t signed_round_q30(sin_q30_t s, int out_frac) {
    const int cut = 30 - out_frac;
    const std::int32_t m = static_cast<std::int32_t>((s.mag + (1u << (cut - 1))) >> cut);
    return s.negative ? -m : m;
}
} // namespace detail

[[nodiscard]] inline q2_14 sin_q2_14(std::uint16_t angle) {
    return q2_14::from_raw(static_cast<std::int16_t>(detail::signed_round_q30(detail::sin_q30(angle), 14)));
}
[[nodiscard]] inline q2_14 cos_q2_14(std::uint16_t angle) {
    return sin_q2_14(static_cast<std::uint16_t>(angle + angle_quarter_turn));
}
[[nodiscard]] inline q16_16 sin_q16_16(std::uint16_t angle) {
    return q16_16::from_raw(detail::signed_round_q30(detail::sin_q30(angle), 16));
}
[[nodiscard]] inline q16_16 cos_q16_16(std::uint16_t angle) {
    return sin_q16_16(static_cast<std::uint16_t>(angle + angle_quarter_turn));
}

} // namespace q3d
