// q3d/geometry/wide.hpp - 64-bit integer helpers of the geometry stage (per-draw, per-vertex and
// per-triangle work only; none of this runs per pixel).
//
// All functions are constexpr, exact and free of undefined behaviour for the documented ranges. The
// divisions with a rounding are math/intdiv.hpp's (round_half_up_div: nearest, ties toward +infinity).
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/math/bits.hpp"
#include "q3d/math/intdiv.hpp"
#include "q3d/math/isqrt.hpp"
#include "q3d/math/scaled.hpp"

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

// The 32-bit products of a 32x16 dot product: each a = hi * 2^16 + lo (hi signed, lo in [0, 2^16)),
// so a*b = hi*b * 2^16 + lo*b with |hi * b| <= 2^30 and |lo * b| < 2^31 (both fit int32), and the
// lo*b parts are split again at bit 14 (lo*b = (lo*b >> 14) * 2^14 + (lo*b & 0x3FFF)) so that their
// sums fit int32 too: 3 * 2^17 and 3 * 2^14. The dot product is then
//     2^16 * hi_sum + 2^14 * mid + low   (hi_sum < 3 * 2^30 in 64 bits; mid, low int32).
struct dot_parts_32x16 {
    std::int64_t hi_sum;
    std::int32_t mid, low;
};

[[nodiscard]] constexpr dot_parts_32x16 dot_32x16_parts(const std::int32_t a[3], const std::int16_t b[3]) {
    // Written out (no loop, no lambda): at -Os GCC keeps either as calls, and the sums in registers.
    const std::uint32_t m16 = 0xFFFFu, m14 = 0x3FFFu;
    const std::int32_t l0 = static_cast<std::int32_t>(static_cast<std::uint32_t>(a[0]) & m16) * b[0];
    const std::int32_t l1 = static_cast<std::int32_t>(static_cast<std::uint32_t>(a[1]) & m16) * b[1];
    const std::int32_t l2 = static_cast<std::int32_t>(static_cast<std::uint32_t>(a[2]) & m16) * b[2];
    const std::uint32_t low = (static_cast<std::uint32_t>(l0) & m14) + (static_cast<std::uint32_t>(l1) & m14) +
                              (static_cast<std::uint32_t>(l2) & m14);
    // arithmetic shifts (GCC, Clang; C++20 semantics)
    const std::int64_t hi = std::int64_t((a[0] >> 16) * b[0]) + (a[1] >> 16) * b[1] + std::int64_t((a[2] >> 16) * b[2]);
    return {hi, (l0 >> 14) + (l1 >> 14) + (l2 >> 14), static_cast<std::int32_t>(low)};
}

// a0*b0 + a1*b1 + a2*b2 exactly (|result| < 2^49) from the 32-bit products above: six MULS, three
// 64-bit additions, no library call. The form ARMv6-M uses; tests/geometry/test_wide.cpp checks it
// against the 64-bit products on the host (boundary sets and a seeded sweep).
[[nodiscard]] constexpr std::int64_t dot_32x16_split(const std::int32_t a[3], const std::int16_t b[3]) {
    const dot_parts_32x16 d = dot_32x16_parts(a, b);
    return (d.hi_sum * 4 + d.mid) * 16384 + d.low;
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

// Clamp a 64-bit value into int32.
[[nodiscard]] constexpr std::int32_t sat32(std::int64_t v) {
    return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : static_cast<std::int32_t>(v));
}

// Whether dot_32x16_q14_small applies: every a_i in [-2^21, 2^21) (matrix entries below 32.0 in
// magnitude: rotations, moderate scales) and |t| <= 2^30 (one OR of the biased entries).
[[nodiscard]] constexpr bool row_is_small(const std::int32_t a[3], std::int32_t t) {
    const std::uint32_t big = 1u << 21;
    const std::uint32_t rows = (static_cast<std::uint32_t>(a[0]) + big) | (static_cast<std::uint32_t>(a[1]) + big) |
                               (static_cast<std::uint32_t>(a[2]) + big);
    return rows < 2 * big && static_cast<std::uint32_t>(t) + (1u << 30) <= (1u << 31);
}

// dot_32x16_q14's value, floor((dot(a, b) + t * 2^14 + 2^13) / 2^14), for a row with row_is_small
// (never saturated there): b_i = bh_i * 2^8 + bl_i (bh_i = b_i >> 8, bl_i = b_i & 0xFF), dot = 2^8 H
// + L with H = sum a_i bh_i (|H| <= 3 * 2^28) and L = sum a_i bl_i (|L| < 3 * 2^29), both int32,
// and floor((dot + 2^13) / 2^14) = (H + ((L + 2^13) >> 8)) >> 6 (nested floors: the bits below 2^8
// cannot carry past 2^14); |V - t| < 3 * 2^22 + 1. Six MULS and no range logic, forced inline (the
// per-face rows of shade/flat.hpp). Exact (tests/geometry/test_wide.cpp against the 64-bit row).
[[gnu::always_inline]] constexpr inline std::int32_t dot_32x16_q14_small(const std::int32_t a[3],
                                                                         const std::int16_t b[3], std::int32_t t) {
    const std::int32_t h = a[0] * (b[0] >> 8) + a[1] * (b[1] >> 8) + a[2] * (b[2] >> 8);
    const std::int32_t l = a[0] * (b[0] & 0xFF) + a[1] * (b[1] & 0xFF) + a[2] * (b[2] & 0xFF);
    return t + ((h + ((l + 8192) >> 8)) >> 6);
}

// sat32(floor((dot(a, b) + t * 2^14 + 2^13) / 2^14)): a q16_16 row times a q2_14 position plus the
// q16_16 translation t, rounded to nearest (ties toward +infinity, detail::shr_round) and saturated -
// transform_point's row. With h_i = (a_i >> 16) * b_i and l_i = (a_i & 0xFFFF) * b_i (int32, as in
// dot_32x16_parts): dot + t*2^14 + 2^13 = 2^14 * (4 H + t + mid) + (low + 2^13) with H = sum h_i,
// mid = sum (l_i >> 14), low = sum (l_i & 0x3FFF), and 0 <= low + 2^13 < 2^13 + 3 * 2^14, so the floor
// is V = 4 H + t + mid + c, c = (low + 2^13) >> 14 in {0, 1, 2}, exactly. Its low 32 bits come from
// wrapping uint32 sums. Whether V fits int32 is decided from E = sum (h_i >> 3) + (t >> 5) +
// (mid >> 5): each shift floors by less than 1, so V / 32 lies in [E, E + 6), and for
// -2^26 <= E <= 2^26 - 7 that puts V in [-2^31, 2^31 - 32]: the wrapped sum is V. Otherwise (a
// vertex at or near the edge of the q16_16 range) V is summed in 64 bits and saturated. A row with
// row_is_small (the usual one) takes dot_32x16_q14_small instead, the same value. All 32-bit
// on ARMv6-M but for that rare case; exact for every input (tests/geometry/test_wide.cpp against the
// 64-bit form).
[[nodiscard]] constexpr std::int32_t dot_32x16_q14_split(const std::int32_t a[3], const std::int16_t b[3],
                                                          std::int32_t t) {
    if (row_is_small(a, t)) return dot_32x16_q14_small(a, b, t);
    const std::uint32_t m16 = 0xFFFFu, m14 = 0x3FFFu;
    const std::int32_t h0 = (a[0] >> 16) * b[0], h1 = (a[1] >> 16) * b[1], h2 = (a[2] >> 16) * b[2];
    const std::int32_t l0 = static_cast<std::int32_t>(static_cast<std::uint32_t>(a[0]) & m16) * b[0];
    const std::int32_t l1 = static_cast<std::int32_t>(static_cast<std::uint32_t>(a[1]) & m16) * b[1];
    const std::int32_t l2 = static_cast<std::int32_t>(static_cast<std::uint32_t>(a[2]) & m16) * b[2];
    const std::int32_t mid = (l0 >> 14) + (l1 >> 14) + (l2 >> 14);
    const std::uint32_t low = (static_cast<std::uint32_t>(l0) & m14) + (static_cast<std::uint32_t>(l1) & m14) +
                              (static_cast<std::uint32_t>(l2) & m14) + 8192u;
    const std::int32_t c = static_cast<std::int32_t>(low >> 14);
    const std::int32_t e = (h0 >> 3) + (h1 >> 3) + (h2 >> 3) + (t >> 5) + (mid >> 5);
    if (e >= -(std::int32_t(1) << 26) && e <= (std::int32_t(1) << 26) - 7) {
        const std::uint32_t hs = static_cast<std::uint32_t>(h0) + static_cast<std::uint32_t>(h1) + static_cast<std::uint32_t>(h2);
        return q3d::detail::bits_as_int32((hs << 2) + static_cast<std::uint32_t>(t) + static_cast<std::uint32_t>(mid) +
                                          static_cast<std::uint32_t>(c));
    }
    return sat32((std::int64_t(h0) + h1 + h2) * 4 + (std::int64_t(t) + mid + c));
}

[[nodiscard]] constexpr std::int32_t dot_32x16_q14(const std::int32_t a[3], const std::int16_t b[3], std::int32_t t) {
    if constexpr (has_long_multiply) {
        return sat32(q3d::detail::shr_round(dot_32x16(a, b) + std::int64_t(t) * 16384, 14));
    } else {
        return dot_32x16_q14_split(a, b, t);
    }
}

// `steps` bits of restoring division by d: each step doubles the remainder r (r < d < 2^31, so 2r
// fits uint32) and appends the next quotient bit to q. The loop of depth_ratio_split and
// unit_fraction14_split.
[[gnu::always_inline]] constexpr inline void restoring_steps(std::uint32_t& q, std::uint32_t& r, std::uint32_t d, int steps) {
    for (int i = 0; i < steps; ++i) {
        r <<= 1;
        q <<= 1;
        if (r >= d) {
            r -= d;
            q |= 1u;
        }
    }
}

// round_half_up_div(z * 65535, w) for 0 <= z <= w, w > 0 (a vertex between the near and far planes)
// from 32-bit operations only: z * 2^16 = q * w + r by two 8-bit digits of 32-bit division when
// w < 2^24, else 16 steps of restoring division (r < w < 2^31, so 2r fits uint32), then
// z * 65535 + w/2 = q * w + (r + w/2 - z), whose last term lies in (-w, 1.5w): one correction of
// -1, 0 or +1. Exact (tests/geometry/test_wide.cpp against the 64-bit division).
[[nodiscard]] constexpr std::int32_t depth_ratio_split(std::int32_t z, std::int32_t w) {
    if (z >= w) return 65535;
    const std::uint32_t d = static_cast<std::uint32_t>(w);
    std::uint32_t r = static_cast<std::uint32_t>(z), q = 0;
    if (d < (1u << 24)) {
        // Two 8-bit digits by 32-bit division (r < d < 2^24, so r * 2^8 fits uint32): one
        // __aeabi_uidivmod each instead of 16 loop steps.
        for (int i = 0; i < 2; ++i) {
            const std::uint32_t n = r << 8;
            q = (q << 8) | (n / d);
            r = n % d;
        }
    } else {
        restoring_steps(q, r, d, 16);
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

// v >> s (arithmetic, 0 <= s < 64) for a result known to fit int32, from the two 32-bit words (on
// ARMv6-M a 64-bit shift by a variable amount is a libgcc call). Exact under that condition.
[[nodiscard]] constexpr std::int32_t shr_to_int32(std::int64_t v, int s) {
    const std::uint64_t u = static_cast<std::uint64_t>(v);
    const std::uint32_t lo = static_cast<std::uint32_t>(u), hi = static_cast<std::uint32_t>(u >> 32);
    if (s == 0) return q3d::detail::bits_as_int32(lo);
    if (s < 32) return q3d::detail::bits_as_int32((lo >> s) | (hi << (32 - s)));
    return q3d::detail::bits_as_int32(hi) >> (s - 32);
}

// c0^2 + c1^2 + c2^2 for |c| < 2^30 (below 3 * 2^60) from 32-bit products only: u = |c| = uh * 2^15
// + ul (uh, ul < 2^15), u^2 = uh^2 * 2^30 + uh*ul * 2^16 + ul^2, so the sum is A * 2^30 + Y * 2^16 + Z
// with A = sum uh^2, Y = sum uh*ul, Z = sum ul^2 (each < 3 * 2^30, uint32). Nine MULS.
struct squares_parts {
    std::uint32_t a, y, z;
};
[[nodiscard]] constexpr squares_parts sum_squares_parts(const std::int32_t c[3]) {
    squares_parts p{0, 0, 0};
    for (int i = 0; i < 3; ++i) {
        const std::uint32_t u = c[i] < 0 ? 0u - static_cast<std::uint32_t>(c[i]) : static_cast<std::uint32_t>(c[i]);
        const std::uint32_t uh = u >> 15, ul = u & 0x7FFFu;
        p.a += uh * uh;
        p.y += uh * ul;
        p.z += ul * ul;
    }
    return p;
}

// The whole sum (constant 64-bit shifts and additions only). Exact (tests/geometry/test_wide.cpp).
[[nodiscard]] constexpr std::uint64_t sum_squares_split(const std::int32_t c[3]) {
    const squares_parts p = sum_squares_parts(c);
    return (std::uint64_t(p.a) << 30) + (std::uint64_t(p.y) << 16) + p.z;
}

// floor(sum / 2^30) (below 3 * 2^30) in 32 bits: A + floor((Y + floor(Z / 2^16)) / 2^14) (Y is whole,
// so flooring Z / 2^16 first changes nothing). Exact (tests/geometry/test_wide.cpp).
[[nodiscard]] constexpr std::uint32_t sum_squares_hi30(const std::int32_t c[3]) {
    const squares_parts p = sum_squares_parts(c);
    return p.a + ((p.y + (p.z >> 16)) >> 14);
}

// floor((c * m + 2^(sh-1)) / 2^sh) (c * m rounded to nearest at bit sh, ties up) for |c| < 2^30,
// m < 2^16, 16 <= sh <= 32, from two 32-bit products: c = ch * 2^16 + cl (ch signed, |ch| < 2^14;
// cl < 2^16), so floor(c*m / 2^16) = A = ch*m + (cl*m >> 16) exactly; with e = sh - 16 the result is
// A + (bit 15 of cl*m) for e = 0 and floor((A + 2^(e-1)) / 2^e) for e >= 1 (the dropped low 16 bits,
// below one unit of A, cannot carry into a multiple of 2^e). Exact (tests/geometry/test_wide.cpp).
[[nodiscard]] constexpr std::int32_t mul_round_shift_split(std::int32_t c, std::uint32_t m, int sh) {
    const std::int32_t ch = c >> 16;
    const std::uint32_t lm = (static_cast<std::uint32_t>(c) & 0xFFFFu) * m;
    const std::int32_t a = ch * static_cast<std::int32_t>(m) + static_cast<std::int32_t>(lm >> 16);
    const int e = sh - 16;
    if (e == 0) return a + static_cast<std::int32_t>((lm >> 15) & 1u);
    return (a + (std::int32_t(1) << (e - 1))) >> e;
}

// floor(sqrt(s)) for s < 2^62 (isqrt64's result) with 32-bit operations for all but the last of its
// 31 base-4 digits: after digit j the remainder s_j - root_j^2 is at most 2 root_j < 2^(32 - j)
// (s_j = floor(s / 4^j) < 2^(62 - 2j)), so digit j's 4 rem + 3 and trial 4 root + 1 stay below
// 2^(33 - j) and fit uint32 for every j >= 1; digit 0 takes 64-bit words (on ARMv6-M ~10
// instructions a digit instead of the 64-bit loop's ~35). Exact (tests/geometry/test_wide.cpp
// against isqrt64).
[[nodiscard]] constexpr std::uint32_t isqrt62_split(std::uint64_t s) {
    const std::uint32_t hi = static_cast<std::uint32_t>(s >> 32), lo = static_cast<std::uint32_t>(s);
    std::uint32_t root = 0, rem = 0;
    // Digits 30..1, read from the top of the two words as they are shifted up (digit 31 is 0).
    std::uint32_t h = (hi << 2) | (lo >> 30), l = lo << 2;
    for (int j = 30; j >= 1; --j) {
        rem = (rem << 2) | (h >> 30);
        h = (h << 2) | (l >> 30);
        l <<= 2;
        root <<= 1;
        const std::uint32_t trial = (root << 1) | 1u;
        if (rem >= trial) {
            rem -= trial;
            root |= 1u;
        }
    }
    // Digit 0: 4 rem + 3 and 4 root + 1 may reach 2^33.
    const std::uint64_t rem64 = (std::uint64_t(rem) << 2) | (lo & 3u);
    const std::uint64_t trial = (std::uint64_t(root) << 2) | 1u;
    return (root << 1) | (rem64 >= trial ? 1u : 0u);
}

// floor(n * 2^14 / d + 1/2) for 0 <= n <= d, 0 < d < 2^31 (the magnitude of div_round_s64(c * 2^14,
// len), math/recip.hpp, whose ties go away from zero): 14 steps of restoring division (the remainder
// stays below d, so doubling it fits uint32), then the rounding on the remainder. Exact
// (tests/geometry/test_wide.cpp against the 64-bit division).
[[nodiscard]] constexpr std::uint32_t unit_fraction14_split(std::uint32_t n, std::uint32_t d) {
    std::uint32_t q = n >= d ? 1u : 0u;
    std::uint32_t r = n - q * d;
    restoring_steps(q, r, d, 14);
    return q + (r >= d - r ? 1u : 0u);
}

// x^2 for any uint32 x, exactly, from three 16x16 products (x = h * 2^16 + l; h*h, h*l and l*l
// each below 2^32) and constant 64-bit shifts: no __aeabi_lmul on ARMv6-M. Tested on every target
// (tests/geometry/test_wide_newton.cpp against the 64-bit product).
[[nodiscard]] constexpr std::uint64_t square_split(std::uint32_t x) {
    const std::uint32_t h = x >> 16, l = x & 0xFFFFu;
    return (std::uint64_t(h * h) << 32) + (std::uint64_t(h * l) << 17) + l * l;
}

// a * b for any uint32 a and b < 2^16, exactly, from two 16x16 products (a's halves times b).
[[nodiscard]] constexpr std::uint64_t mul_u32_u16_split(std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t((a >> 16) * b) << 16) + (a & 0xFFFFu) * b;
}

// floor(a * m / 2^16) for any uint32 a, m < 2^16, from two 16x16 products (the low half's product
// floors once: a = ah * 2^16 + al, ah * m is whole). Below 2^32.
[[nodiscard]] constexpr std::uint32_t mul_hi16_u32(std::uint32_t a, std::uint32_t m) {
    return (a >> 16) * m + (((a & 0xFFFFu) * m) >> 16);
}

// The estimates of isqrt62_newton and unit_fraction14_newton (below), before their exact checks.
namespace detail {
// sqrt(s) for 2^58 <= s < 2^62 to within a few units, from inv = rsqrt32(floor(s / 2^30))
// (1/sqrt(s) = inv.m * 2^-(inv.shift + 15) * (1 + e), |e| < 2^-15.40; the figures below were derived
// for rsqrt32's earlier bound 2^-15.19 and hold a fortiori):
//   x0 = t * inv * 2^15 (t = floor(s / 2^30)) = sqrt(s) (1 + e), truncated by at most 4;
//   one Newton step x1 = x0 + (s - x0^2) / (2 sqrt(s)), the division a product by the same inv:
//   the first-order terms cancel, x1 = sqrt(s) (1 - 1.5 e^2 - ...) (at most 2.3 below), and the
//   truncations take less than 1 more. So floor(sqrt(s)) - x1 lies in [-1, 3] (measured -1..1,
//   tests/geometry/test_wide_newton.cpp).
[[nodiscard]] constexpr std::uint32_t isqrt62_estimate(std::uint64_t s, scaled_u16 inv) {
    const std::uint32_t t = static_cast<std::uint32_t>(s >> 30);  // in [2^28, 2^32): inv.shift 29..31
    // x0 = t * m * 2^(15 - shift) = floor(t * m / 2^16) * 2^(31 - shift) (< 2^31 (1 + 2^-15)).
    const std::uint32_t x0 = mul_hi16_u32(t, inv.m) << (31 - inv.shift);
    // e = s - x0^2, |e| <= 2 sqrt(s) * 2^15.8 < 2^48; e / 2^17 fits int32.
    const std::int64_t e = static_cast<std::int64_t>(s) - static_cast<std::int64_t>(square_split(x0));
    const std::int32_t e17 = static_cast<std::int32_t>(e >> 17);
    // e * inv / 2 = e * m * 2^-(shift + 16) = floor(e17 * m / 2^16) * 2^(17 - shift); |e17 >> 16| <=
    // 2^15, so (e17 >> 16) * m fits int32.
    const std::int32_t p = (e17 >> 16) * static_cast<std::int32_t>(inv.m) +
                           static_cast<std::int32_t>(((static_cast<std::uint32_t>(e17) & 0xFFFFu) * inv.m) >> 16);
    return x0 + static_cast<std::uint32_t>(p >> (inv.shift - 17));
}

// floor(n * 2^14 / d) for 0 <= n <= d within 1/2 + 0.06 below: floor(n * m * 2^-(shift + 1)) from
// two products, with inv.m * 2^-(inv.shift + 15) ~= 1/d (inv.shift 29..31) to within a relative
// 2^-15.19 + 2^-29 (then n * m * 2^-(shift + 1) lies within 0.4384 + 2^-14 < 0.44 of n * 2^14 / d, so
// its floor is the rounded quotient or one less). <= 2^14.
[[nodiscard]] constexpr std::uint32_t unit_fraction14_estimate(std::uint32_t n, scaled_u16 inv) {
    return mul_hi16_u32(n, inv.m) >> (inv.shift - 15);
}
} // namespace detail

// floor(sqrt(s)) for 2^58 <= s < 2^62 (isqrt62_split's result: the faces' squared lengths) given
// inv = rsqrt32(floor(s / 2^30)) (math/rsqrt.hpp; the caller keeps it to divide by the root,
// unit_fraction14_newton): detail::isqrt62_estimate, then d = s - x^2 (exact: square_split, 64-bit
// additions) moves x one unit at a time until 0 <= d <= 2x, that is x = floor(sqrt(s)). Exact for
// every s of the range (tests/geometry/test_wide_newton.cpp against isqrt64: boundary sets, every
// bit length, a seeded sweep), without isqrt62_split's 31 digit steps.
[[nodiscard]] constexpr std::uint32_t isqrt62_newton(std::uint64_t s, scaled_u16 inv) {
    std::uint32_t x = detail::isqrt62_estimate(s, inv);
    std::int64_t d = static_cast<std::int64_t>(s) - static_cast<std::int64_t>(square_split(x));
    while (d < 0) {  // x^2 > s: (x - 1)^2 = x^2 - 2x + 1
        --x;
        d += 2 * std::int64_t(x) + 1;
    }
    while (d > 2 * std::int64_t(x)) {  // (x + 1)^2 <= s
        d -= 2 * std::int64_t(x) + 1;
        ++x;
    }
    return x;
}

// floor(n * 2^14 / d + 1/2) for 0 <= n <= d (unit_fraction14_split's result) where d =
// isqrt62_newton(s, inv), 2^29 <= d < 2^31, and inv = rsqrt32(floor(s / 2^30)), so that inv.m *
// 2^-(inv.shift + 15) ~= 1/sqrt(s) ~= 1/d (relative error < 2^-15.40 from rsqrt32's exhaustively
// measured bound, + 2^-29; the figures below use the earlier 2^-15.19, which still
// holds): detail::unit_fraction14_estimate q is the rounded quotient or one less,
// and one exact test picks it: q + 1 iff n * 2^14 / d + 1/2 >= q + 1, i.e. rho = n * 2^15 - u d >= 0
// with u = 2q + 1 (ties, rho = 0, go up as unit_fraction14_split's). rho in 32-bit words: with d =
// D * 2^15 + d0 (d0 < 2^15), rho = 2^15 P - Q, P = n - u D, Q = u d0 (< 2^31); |rho| < 4d, so P is
// small and its wrapped 32-bit value exact, and rho >= 0 iff P >= ceil(Q / 2^15). Three products,
// no 64-bit word. Exact (tests/geometry/test_wide_newton.cpp against the 64-bit division).
[[nodiscard]] constexpr std::uint32_t unit_fraction14_newton(std::uint32_t n, std::uint32_t d, scaled_u16 inv) {
    const std::uint32_t q = detail::unit_fraction14_estimate(n, inv);
    const std::uint32_t u = 2 * q + 1;
    const std::int32_t p = q3d::detail::bits_as_int32(n - u * (d >> 15));
    const std::int32_t ceil_q = static_cast<std::int32_t>((u * (d & 0x7FFFu) + 0x7FFFu) >> 15);
    return q + (p >= ceil_q ? 1u : 0u);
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
