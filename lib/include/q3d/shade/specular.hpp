// q3d/shade/specular.hpp - the specular law t^n from math's pow_table, read with finer input.
//
// The kernels read t = max(0, N.H) with 20 fraction bits (the exact 2.28 dot product rounded), not
// the 1.15 of pow_table::lookup: near t = 1 the slope of t^n is n, so a 1.15 input alone would cost
// up to n / 2^16 of full scale (0.5 LSB at n = 128). specular_lookup interpolates linearly between
// the table's entries with that finer fraction. PER-PIXEL: 32-bit operations, one 16x16->32-sized
// multiply ((b - a) <= 2^15 times a fraction < 2^(20 - bits) <= 2^15).
// Table size: bits 5..15 (33 .. 32769 uint16 entries, caller-owned, built once per draw with
// pow_table::build). Interpolation error ~ 2^-2bits * n^2 / 8 of full scale (math/pow.hpp);
// recommended_specular_bits(n) keeps it below 0.05 LSB (measured by tests/shade: 0.035 LSB at n = 128
// with 12 bits); firmware short of RAM trades accuracy for fewer bits.
#pragma once
#include <cstdint>

#include "q3d/math/bits.hpp"
#include "q3d/math/pow.hpp"

namespace q3d::shade {

using specular_table = q3d::pow_table;

// What kernels without feature_specular take instead of a table: nothing.
struct no_specular {};

inline constexpr int min_specular_bits = 5;
inline constexpr int max_specular_bits = 15;

// Where N.H (2^-20 units) is taken from 1 - |N - H|^2 / 2 rather than the dot product
// (evaluate.hpp half_dot_t20): 1 - t < 16 / n from n = 128 on, at most 1/8, where the dot product's
// error n t^(n-1) dt would show (n = 256: 2 LSB, n = 1024: 8 LSB); below n = 128 never (the dot
// product is within 0.1 LSB there: tests/shade ShininessExtremesAgainstDouble), so those draws pay
// one compare.
[[nodiscard]] constexpr std::int32_t near_peak_t20_for(std::uint32_t n) {
    if (n < 128) return INT32_MAX;
    const std::uint32_t band = (1u << 24) / n;  // 16 / n in 2^-20 units, <= 2^17
    return (1 << 20) - static_cast<std::int32_t>(band);
}

// What the per-pixel lookup reads of a table, computed once per draw (specular_reader): the entries,
// the shift s = 20 - bits, the fraction mask 2^s - 1, the rounding half 2^(s-1) and where the
// near-peak form of N.H starts. Plain 32-bit fields: the kernels' loops load each with one
// instruction, and none of them is recomputed per pixel.
struct specular_reader {
    const std::uint16_t* e = nullptr;
    std::uint32_t shift = 0, mask = 0, half = 0, top = 0;  // top = 2^bits, the last entry's index
    std::int32_t near = INT32_MAX;                         // near_peak_t20_for(n)
};

[[nodiscard]] constexpr specular_reader reader_of(const specular_table& tab) {
    const std::uint32_t s = static_cast<std::uint32_t>(20 - tab.bits());
    return {tab.entries(), s, (1u << s) - 1u, (1u << s) >> 1, 1u << tab.bits(), near_peak_t20_for(tab.exponent())};
}

// t^n in 1.15 (0..32768) for a signed t in 2^-20 units, read as max(0, t) (above 2^20: saturated).
// Needs the table's bits in 5..15 (prepare_specular checks it); a default-constructed table (bits 1)
// is never read this way. Linear interpolation between entries i = t >> s and i + 1 with
// f = t mod 2^s, rounded to nearest: e[i] + ((e[i+1] - e[i]) * f + 2^(s-1)) >> s. One unsigned compare
// decides the common case 0 <= t < 2^20; t <= 0 reads e[0] (i = f = 0), t >= 2^20 reads e[2^bits]
// (the formula at i = 2^bits - 1, f = 2^s gives exactly that: entries never decrease). Forced inline
// (Q3D_MATH_HOT): it runs once per evaluated pixel and light.
[[nodiscard]] Q3D_MATH_HOT constexpr std::uint32_t specular_lookup_signed(const specular_reader& r, std::int32_t t) {
    const std::uint32_t u = static_cast<std::uint32_t>(t);
    if (u >= (1u << 20)) return r.e[t < 0 ? 0u : r.top];
    const std::uint32_t i = u >> r.shift;
    const std::uint32_t a = r.e[i], b = r.e[i + 1];
    return a + (((b - a) * (u & r.mask) + r.half) >> r.shift);
}

// The same for an unsigned t20 (any value above 2^20 saturates).
[[nodiscard]] Q3D_MATH_HOT constexpr std::uint32_t specular_lookup(const specular_reader& r, std::uint32_t t20) {
    return specular_lookup_signed(r, static_cast<std::int32_t>(t20 < (1u << 20) ? t20 : (1u << 20)));
}

[[nodiscard]] Q3D_MATH_HOT constexpr std::uint32_t specular_lookup(const specular_table& tab, std::uint32_t t20) {
    return specular_lookup(reader_of(tab), t20);
}

// The smallest table (bits 10..15) whose interpolation error n^2 / 8 * 2^-2bits stays below 0.05 LSB
// of an 8-bit channel: 10 bits up to n = 40, 12 up to 160, 13 up to 320, 15 for n = 1024 (64 KB).
[[nodiscard]] constexpr int recommended_specular_bits(int n) {
    int bits = 10;
    // n^2 * 255 / 8 <= 0.05 * 4^bits  <=>  n^2 * 255 * 20 <= 8 * 4^bits
    while (bits < max_specular_bits &&
           std::uint64_t(n) * std::uint64_t(n) * 255u * 20u > (std::uint64_t(8) << (2 * bits)))
        ++bits;
    return bits;
}

// Builds `tab` over caller storage for exponent n; bad_argument unless bits is in 5..15.
[[nodiscard]] inline status prepare_specular(specular_table& tab, std::uint16_t* storage, std::size_t count,
                                             int bits, int n) {
    if (bits < min_specular_bits || bits > max_specular_bits || n < 1) return status::bad_argument;
    return tab.build(storage, count, bits, static_cast<std::uint32_t>(n));
}

} // namespace q3d::shade
