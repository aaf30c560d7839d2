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

// t^n in 1.15 (0..32768) for t in 2^-20 units (0..2^20; above: saturated). Needs the table's bits in
// 5..15 (prepare_specular checks it); a default-constructed table (bits 1) is never read this way.
// Forced inline (Q3D_MATH_HOT): it runs once per evaluated pixel and light.
[[nodiscard]] Q3D_MATH_HOT constexpr std::uint32_t specular_lookup(const specular_table& tab, std::uint32_t t20) {
    t20 = t20 < (1u << 20) ? t20 : (1u << 20);
    const int s = 20 - tab.bits();
    const std::uint32_t last = (1u << tab.bits()) - 1u;
    const std::uint32_t i = (t20 >> s) < last ? (t20 >> s) : last;
    const std::uint32_t f = t20 - (i << s);  // 0 .. 2^s
    const std::uint16_t* e = tab.entries();
    const std::uint32_t a = e[i], b = e[i + 1];
    return a + (((b - a) * f + ((1u << s) >> 1)) >> s);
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
