// q3d/geometry/wide.hpp - 64-bit integer helpers of the geometry stage (per-draw, per-vertex and
// per-triangle work only; none of this runs per pixel).
//
// All functions are constexpr, exact and free of undefined behaviour for the documented ranges.
#pragma once
#include <cstdint>

#include "q3d/math/isqrt.hpp"

namespace q3d::geo {

// floor(n / d) for d > 0 (C++ division truncates toward zero; this rounds toward -infinity).
[[nodiscard]] constexpr std::int64_t floor_div(std::int64_t n, std::int64_t d) {
    const std::int64_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}

// n / d rounded to nearest, ties toward +infinity, for d > 0 and |n| + d/2 < 2^63: floor((n + d/2) / d)
// (for odd d no tie exists, and floor((n + (d-1)/2) / d) is still the nearest integer).
[[nodiscard]] constexpr std::int64_t div_round(std::int64_t n, std::int64_t d) {
    return floor_div(n + d / 2, d);
}

// Number of significant bits of |v| (0 for 0). |v| < 2^63.
[[nodiscard]] constexpr int bit_length(std::int64_t v) {
    std::uint64_t u = static_cast<std::uint64_t>(v < 0 ? -v : v);
    int n = 0;
    while (u != 0) { u >>= 1; ++n; }
    return n;
}

// Clamp a 64-bit value into int32.
[[nodiscard]] constexpr std::int32_t sat32(std::int64_t v) {
    return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : static_cast<std::int32_t>(v));
}

// The vector (x, y, z) scaled to length 2^frac_bits, each component rounded to nearest (ties toward
// +infinity). Components may be any int64 with |c| < 2^62. Returns false (and leaves out alone) for the
// zero vector. Before the square root the vector is shifted down (truncating) until every component is
// below 2^30, so the direction carries at least 29 significant bits: for frac_bits <= 16 the result is
// within 1 LSB of the exact unit vector per component (measured in tests/geometry/test_camera.cpp).
[[nodiscard]] constexpr bool normalize_wide(std::int64_t x, std::int64_t y, std::int64_t z, int frac_bits,
                                            std::int32_t out[3]) {
    int bits = bit_length(x);
    if (bit_length(y) > bits) bits = bit_length(y);
    if (bit_length(z) > bits) bits = bit_length(z);
    if (bits == 0) return false;
    const int s = bits > 30 ? bits - 30 : 0;
    // Scale small vectors up too, so a tiny vector keeps its precision through the square root.
    const int up = bits < 30 ? 30 - bits : 0;
    const std::int64_t c[3] = {(x >> s) * (std::int64_t(1) << up), (y >> s) * (std::int64_t(1) << up),
                               (z >> s) * (std::int64_t(1) << up)};
    const std::uint64_t len2 = static_cast<std::uint64_t>(c[0] * c[0]) + static_cast<std::uint64_t>(c[1] * c[1]) +
                               static_cast<std::uint64_t>(c[2] * c[2]);
    // Length with 2 extra fraction bits: sqrt(16 * len2) = 4 * len, so rounding of the root is ~1/8 LSB
    // of the 30-bit component scale. 16 * len2 < 16 * 3 * 2^60 overflows uint64, so take sqrt(len2 * 4)
    // (< 2^63) for one extra bit instead.
    const std::uint64_t len_x2 = q3d::isqrt64(len2 * 4u);  // 2 * len, truncated
    if (len_x2 == 0) return false;
    for (int i = 0; i < 3; ++i) {
        // c * 2^F / len = (c * 2^(F+1)) / (2 len); |c| < 2^30, F <= 30 -> |numerator| < 2^61.
        out[i] = static_cast<std::int32_t>(div_round(c[i] * (std::int64_t(1) << (frac_bits + 1)),
                                                     static_cast<std::int64_t>(len_x2)));
    }
    return true;
}

} // namespace q3d::geo
