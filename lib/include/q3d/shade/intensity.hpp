// q3d/shade/intensity.hpp - per-channel intensities inside the span kernels, and packing them.
//
// An intensity is unsigned 8.16 in a uint32 (see light.hpp): 255 << 16 is full scale. Kernels keep
// three of them (r, g, b), interpolate them with signed 32-bit steps, and round once, to nearest
// (ties up), when packing into a pixel format. 32-bit operations only: per-pixel safe.
#pragma once
#include <cstdint>
#include <type_traits>

#include "q3d/math/bits.hpp"
#include "q3d/pixel.hpp"

namespace q3d::shade {

inline constexpr int intensity_frac_bits = 16;
inline constexpr std::uint32_t intensity_full = 255u << intensity_frac_bits;

struct rgb_intensity {
    std::uint32_t r = 0, g = 0, b = 0;  // 8.16, each <= intensity_full
};

// Saturate a non-negative 8.16 sum to full scale (never wraps: callers keep sums below 2^32).
[[nodiscard]] constexpr std::uint32_t saturate_intensity(std::uint32_t v) {
    return v > intensity_full ? intensity_full : v;
}

// 8.16 -> the nearest 8-bit channel value (ties up). Input <= intensity_full, so the result <= 255.
[[nodiscard]] constexpr unsigned channel_of(std::uint32_t v) {
    return (v + (1u << (intensity_frac_bits - 1))) >> intensity_frac_bits;
}

// Forced inline (Q3D_MATH_HOT, math/bits.hpp): once per written pixel, and a call costs a Cortex-M0
// about what the packing does.
template <class Format>
[[nodiscard]] Q3D_MATH_HOT constexpr Format pack(const rgb_intensity& i) {
    return Format::from_rgb8(channel_of(i.r), channel_of(i.g), channel_of(i.b));
}

// The rounding half of channel_of, added once to a sum that pack_biased then packs.
inline constexpr std::uint32_t channel_round = 1u << (intensity_frac_bits - 1);

// pack(saturate(v)) for each channel of i = v + channel_round (v < 2^30): channel_of is monotone and
// channel_of(intensity_full) = 255, so channel_of(min(v, full)) = min((v + 2^15) >> 16, 255). The
// per-pixel kernel adds the half once per draw (into the ambient term) and saturates the 8-bit value
// with one small compare. Same pixels as pack(saturate), bit for bit (tests/shade).
// RGB565 keeps each channel's top bits (pixel.hpp: (c8 & 0xF8) << 8 and so on), and
// min(v >> 16, 255) >> k = min(v >> (16 + k), 2^(8-k) - 1): the narrow channel is saturated directly,
// without the masks (tests/shade: ShadeLighting.PackBiasedMatchesPack, every channel value).
template <class Format>
[[nodiscard]] Q3D_MATH_HOT constexpr Format pack_biased(const rgb_intensity& i) {
    auto top = [](std::uint32_t v, int drop) {  // min(v >> (16 + drop), 255 >> drop)
        const std::uint32_t c = v >> (intensity_frac_bits + drop), hi = 255u >> drop;
        return c < hi ? c : hi;
    };
    if constexpr (std::is_same_v<Format, rgb565>) {
        return {static_cast<std::uint16_t>((top(i.r, 3) << 11) | (top(i.g, 2) << 5) | top(i.b, 3))};
    } else {
        return Format::from_rgb8(top(i.r, 0), top(i.g, 0), top(i.b, 0));
    }
}

// Per-pixel step between two intensities `2^k` pixels apart: (b - a) / 2^k rounded toward zero, so
// a + i * step (0 <= i <= 2^k) never leaves [min(a, b), max(a, b)]: no under- or overflow, ever.
// The rounding costs at most i * 2^-16 LSB at the i-th pixel of a segment.
[[nodiscard]] constexpr std::int32_t step_shift(std::uint32_t a, std::uint32_t b, int k) {
    const std::int32_t d = static_cast<std::int32_t>(b) - static_cast<std::int32_t>(a);  // |d| < 2^24
    return d >= 0 ? (d >> k) : -((-d) >> k);
}

// a + step in unsigned arithmetic (see step_shift for why it stays in range).
[[nodiscard]] constexpr std::uint32_t advance(std::uint32_t a, std::int32_t step) {
    return a + static_cast<std::uint32_t>(step);
}

} // namespace q3d::shade
