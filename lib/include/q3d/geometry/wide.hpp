// q3d/geometry/wide.hpp - 64-bit integer helpers of the geometry stage (per-draw, per-vertex and
// per-triangle work only; none of this runs per pixel).
//
// All functions are constexpr, exact and free of undefined behaviour for the documented ranges. The
// divisions with a rounding are math/intdiv.hpp's (round_half_up_div: nearest, ties toward +infinity).
#pragma once
#include <cstdint>

#include "q3d/math/bits.hpp"
#include "q3d/math/intdiv.hpp"
#include "q3d/math/isqrt.hpp"

namespace q3d::geo {

// Whether the target has a 32x32 -> 64-bit multiply instruction. ARMv6-M (Cortex-M0/M0+) has none and
// calls __aeabi_lmul for every 64-bit product; there the products below are split into 16-bit halves
// (32-bit MULS only). Both forms are exact, so this picks speed, never a result.
// ARMv6-M has no divide instruction either: a 64-bit division is a long libgcc loop there.
#if defined(__ARM_ARCH_6M__)
inline constexpr bool has_long_multiply = false;
inline constexpr bool has_hardware_divide = false;
#else
inline constexpr bool has_long_multiply = true;
inline constexpr bool has_hardware_divide = true;
#endif

// a0*b0 + a1*b1 + a2*b2 exactly (|result| < 2^49) from 32-bit products only: each a = hi * 2^16 + lo
// (hi signed, lo in [0, 2^16)), |hi * b| <= 2^30 and |lo * b| < 2^31 fit int32; the sums are int64
// (3 * 2^30 overflows int32). The form ARMv6-M uses; tests/geometry/test_wide.cpp checks it on the host.
[[nodiscard]] constexpr std::int64_t dot_32x16_split(const std::int32_t a[3], const std::int16_t b[3]) {
    std::int64_t hi = 0, lo = 0;
    for (int i = 0; i < 3; ++i) {
        hi += std::int64_t((a[i] >> 16) * b[i]);  // arithmetic shift (GCC and Clang; C++20 semantics)
        lo += std::int64_t(static_cast<std::int32_t>(static_cast<std::uint32_t>(a[i]) & 0xFFFFu) * b[i]);
    }
    return hi * 65536 + lo;
}

// The same dot product: the dot product of a q16_16 matrix row with a q2_14 vector, the per-vertex
// product of transform.hpp and shade/vertex.hpp.
[[nodiscard]] constexpr std::int64_t dot_32x16(const std::int32_t a[3], const std::int16_t b[3]) {
    if constexpr (has_long_multiply) {
        return std::int64_t(a[0]) * b[0] + std::int64_t(a[1]) * b[1] + std::int64_t(a[2]) * b[2];
    } else {
        return dot_32x16_split(a, b);
    }
}

// round_half_up_div(z * 65535, w) for 0 <= z <= w, w > 0 (a vertex between the near and far planes)
// from 32-bit operations only: z * 2^16 = q * w + r by 16 steps of restoring division (r < w < 2^31,
// so 2r fits uint32), then z * 65535 + w/2 = q * w + (r + w/2 - z), whose last term lies in (-w, 1.5w):
// one correction of -1, 0 or +1. Exact (tests/geometry/test_wide.cpp against the 64-bit division).
[[nodiscard]] constexpr std::int32_t depth_ratio_split(std::int32_t z, std::int32_t w) {
    if (z >= w) return 65535;
    const std::uint32_t d = static_cast<std::uint32_t>(w);
    std::uint32_t r = static_cast<std::uint32_t>(z), q = 0;
    for (int i = 0; i < 16; ++i) {
        r <<= 1;
        q <<= 1;
        if (r >= d) {
            r -= d;
            q |= 1u;
        }
    }
    const std::int64_t t = std::int64_t(r) + w / 2 - z;
    return static_cast<std::int32_t>(q) + (t >= w ? 1 : (t < 0 ? -1 : 0));
}

// Number of significant bits of |v| (0 for 0). |v| < 2^63.
// Two count-leading-zeros on the 32-bit halves (math/bits.hpp), not a loop over the bits.
[[nodiscard]] constexpr int bit_length(std::int64_t v) {
    const std::uint64_t u = static_cast<std::uint64_t>(v < 0 ? -v : v);
    const std::uint32_t hi = static_cast<std::uint32_t>(u >> 32), lo = static_cast<std::uint32_t>(u);
    return hi != 0 ? 64 - clz32(hi) : 32 - clz32(lo);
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
        out[i] = static_cast<std::int32_t>(round_half_up_div(c[i] * (std::int64_t(1) << (frac_bits + 1)),
                                                     static_cast<std::int64_t>(len_x2)));
    }
    return true;
}

} // namespace q3d::geo
