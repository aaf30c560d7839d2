// q3d/shade/adaptive.hpp - choosing the segment length 2^k of a triangle from an error budget.
//
// Linear interpolation of I over a segment of length L errs by at most L^2/8 * max|I''| (the
// interpolation remainder). Along a span the interpolated normal is N(x) = A + x*D, and u = N/|N|
// turns at a rate |u'| <= |D|/|N| =: w (radians per pixel), with |u''| <= 1.62 w^2 (the golden ratio
// bounds b^2 + 2|a|b over a^2 + b^2 = 1, a and b D's parts along and across u). So, per light,
//   diffuse  kd*(u.L):          |I''| <= 1.62 kd w^2
//   specular ks*(u.H)^n:        |I''| <= ks w^2 (n(n-1) t^(n-2)(1-t^2) + 1.62 n) <= ks w^2 * 4n
// and for point lights or a local viewer L and H turn too, at most at |dP/dx| / distance, which adds
// to w. With W = 1.62 * sum kd + 4n * sum ks (the channel maxima) the segment is safe when
//   4^k * w^2 * W <= 8 * budget.
// The clamp max(0, N.L) puts a kink at the terminator that this bound does not see; the measured
// errors (docs/shading.md) include it.
//
// Inputs are integers: w in 2^-16 rad/pixel, W and the budget in 8.8 LSB. choose_k() uses 64-bit
// multiplies and one division: per-triangle setup only (never per pixel).
#pragma once
#include <cstdint>

#include "q3d/math/clamp.hpp"
#include "q3d/math/intdiv.hpp"
#include "q3d/math/isqrt.hpp"
#include "q3d/math/pow.hpp"
#include "q3d/math/rsqrt.hpp"
#include "q3d/shade/setup.hpp"

namespace q3d::shade {

inline constexpr int max_segment_k = 8;  // segments of at most 256 pixels

namespace detail {
// a * b, the C++ product (modulo 2^64), without a libgcc call where the Cortex-M0 needs one: when
// both operands fit 32 bits, from mul_32x32's inline 16-bit products (~17 instructions; __aeabi_lmul
// costs ~40), one 32-bit multiply when both fit 16 bits. Other CPUs multiply 64-bit values inline:
// there it is the plain product (slow_mul64 false), and so are mul_s64 and dot3. The bounds below
// multiply through these (the same values). Exact, no overflow beyond the plain product's.
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
inline constexpr bool slow_mul64 = true;  // Thumb-1: no long multiply, 64-bit products are calls
#else
inline constexpr bool slow_mul64 = false;
#endif
// The split forms (what ARMv6-M runs; tests/shade/test_adaptive_arith.cpp checks them on every CPU).
[[nodiscard]] constexpr std::uint64_t mul_u64_split(std::uint64_t a, std::uint64_t b) {
    if (((a | b) >> 32) == 0) {
        if (((a | b) >> 16) == 0) return std::uint32_t(a) * std::uint32_t(b);
        const q3d::detail::u64_words p = q3d::detail::mul_32x32(std::uint32_t(a), std::uint32_t(b));
        return (std::uint64_t(p.hi) << 32) | p.lo;
    }
    return a * b;
}
// The signed product of values whose product fits int64 (every caller's): one 32-bit multiply when
// both lie in [-2^15, 2^15) (|a * b| <= 2^30), else mul_u64_split of the magnitudes.
[[nodiscard]] constexpr std::int64_t mul_s64_split(std::int64_t a, std::int64_t b) {
    if (std::uint64_t(a) + 32768u < 65536u && std::uint64_t(b) + 32768u < 65536u)  // modular: no overflow
        return std::int32_t(a) * std::int32_t(b);
    const std::uint64_t ua = a < 0 ? 0 - std::uint64_t(a) : std::uint64_t(a);
    const std::uint64_t ub = b < 0 ? 0 - std::uint64_t(b) : std::uint64_t(b);
    const std::uint64_t p = mul_u64_split(ua, ub);
    return (a < 0) != (b < 0) ? -static_cast<std::int64_t>(p) : static_cast<std::int64_t>(p);
}
[[nodiscard]] constexpr std::uint64_t mul_u64(std::uint64_t a, std::uint64_t b) {
    if constexpr (slow_mul64) return mul_u64_split(a, b);
    return a * b;
}
[[nodiscard]] constexpr std::int64_t mul_s64(std::int64_t a, std::int64_t b) {
    if constexpr (slow_mul64) return mul_s64_split(a, b);
    return a * b;
}
// a . b of an int32 vector and an int32 or int64 one (normals, light vectors, sums of normals: every
// |product| < 2^62), exact in int64: three 32-bit products when every |a_i| < 2^15 and |b_i| < 2^16
// (each < 2^31; q2_14 normals and their sums of three always are), else mul_s64_split.
[[nodiscard, gnu::always_inline]] constexpr std::int64_t dot3_small(const std::int32_t* a, const std::int32_t* b) {
    return std::int64_t(a[0] * b[0]) + std::int64_t(a[1] * b[1]) + std::int64_t(a[2] * b[2]);
}
[[nodiscard]] constexpr std::int64_t dot3_wide(const std::int32_t* a, const std::int64_t* b) {
    return mul_s64_split(a[0], b[0]) + mul_s64_split(a[1], b[1]) + mul_s64_split(a[2], b[2]);
}
[[nodiscard, gnu::always_inline]] constexpr std::uint32_t max_bits3(const std::int32_t* v) { return abs_u32(v[0]) | abs_u32(v[1]) | abs_u32(v[2]); }
[[nodiscard]] constexpr std::int64_t dot3_split(const std::int32_t* a, const std::int32_t* b) {
    if (max_bits3(a) < (1u << 15) && max_bits3(b) < (1u << 16)) return dot3_small(a, b);
    const std::int64_t wb[3] = {b[0], b[1], b[2]};
    return dot3_wide(a, wb);
}
[[nodiscard]] constexpr std::int64_t dot3_split(const std::int32_t* a, const std::int64_t* b) {
    const bool fit = std::uint64_t(b[0]) + 65535u < 131071u && std::uint64_t(b[1]) + 65535u < 131071u &&
                     std::uint64_t(b[2]) + 65535u < 131071u;  // |b_i| < 2^16, in modular arithmetic
    if (fit && max_bits3(a) < (1u << 15)) {
        const std::int32_t nb[3] = {std::int32_t(b[0]), std::int32_t(b[1]), std::int32_t(b[2])};
        return dot3_small(a, nb);
    }
    return dot3_wide(a, b);
}
[[nodiscard]] constexpr std::int64_t dot3(const std::int32_t* a, const std::int32_t* b) {
    if constexpr (slow_mul64) return dot3_split(a, b);
    return std::int64_t(a[0]) * b[0] + std::int64_t(a[1]) * b[1] + std::int64_t(a[2]) * b[2];
}
[[nodiscard]] constexpr std::int64_t dot3(const std::int32_t* a, const std::int64_t* b) {
    if constexpr (slow_mul64) return dot3_split(a, b);
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// kd * 37 / 32 (the diffuse curvature weight of a light term, 8.8), truncated: in 32 bits for the
// terms setup makes (kd <= 65280 < 2^17, so kd * 37 < 2^23), the same value as in 64.
[[nodiscard]] constexpr std::uint64_t diffuse_curvature(std::uint32_t kd) {
    return kd < (1u << 17) ? std::uint64_t((kd * 37u) / 32u) : (std::uint64_t(kd) * 37u) / 32u;
}

// floor(a * b / 2^15), exact: from two 32-bit products when a < 2^17 and b < 2^29
// (a * (b >> 15) < 2^31, a * (b & 0x7FFF) < 2^32; floor((a bh 2^15 + a bl) / 2^15) = a bh + floor(a bl
// / 2^15)), else one 64-bit product (the Cortex-M0 has no 32x32->64 multiply: a libgcc call).
[[nodiscard]] constexpr std::uint64_t mul_shr15(std::uint32_t a, std::uint32_t b) {
    if (a < (1u << 17) && b < (1u << 29)) return std::uint64_t(a * (b >> 15)) + ((a * (b & 0x7FFFu)) >> 15);
    return (std::uint64_t(a) * b) >> 15;
}

// a * b saturated at 2^63 (setup arithmetic): min(a * b, 2^63), exact, without a division or a
// 64-bit multiply call. Both above 2^32: the product is >= 2^64. Else x = the one below 2^32 and
// y = hi * 2^32 + lo the other: x * hi >= 2^31 already puts the product at 2^63 or more; otherwise
// it is (x * hi) * 2^32 + x * lo < 2^63 + 2^64, which wraps uint64 at most once (then it is > 2^63
// too). Each x * word is mul_32x32 (inline 16-bit products on a Cortex-M0). tests/shade/
// test_adaptive_arith.cpp checks it against a 128-bit reference.
[[nodiscard]] constexpr std::uint64_t sat_mul(std::uint64_t a, std::uint64_t b) {
    constexpr std::uint64_t cap = std::uint64_t(1) << 63;
    const bool a_small = (a >> 32) == 0;
    if (!a_small && (b >> 32) != 0) return cap;
    const std::uint32_t x = static_cast<std::uint32_t>(a_small ? a : b);
    const std::uint64_t y = a_small ? b : a;
    const q3d::detail::u64_words lo = q3d::detail::mul_32x32(x, static_cast<std::uint32_t>(y));
    const std::uint64_t low = (std::uint64_t(lo.hi) << 32) | lo.lo;
    if ((y >> 32) == 0) return low > cap ? cap : low;
    const q3d::detail::u64_words hi = q3d::detail::mul_32x32(x, static_cast<std::uint32_t>(y >> 32));
    if (hi.hi != 0 || hi.lo >= (1u << 31)) return cap;
    const std::uint64_t top = std::uint64_t(hi.lo) << 32;
    const std::uint64_t p = top + low;
    return (p < top || p > cap) ? cap : p;
}

// ceil(x / (6 * 2^32)) for x <= 2^63 (a sat_mul result), in 32 bits: ceil(ceil(x / 2^32) / 6), the
// same integer (nested ceilings of positive divisors compose), ceil(x / 2^32) <= 2^31.
[[nodiscard]] constexpr std::uint64_t ceil_div_6_2_32(std::uint64_t x) {
    const std::uint32_t c = static_cast<std::uint32_t>(x >> 32) + (static_cast<std::uint32_t>(x) != 0 ? 1u : 0u);
    return (c + 5u) / 6u;
}

// a / b (b > 0) for the bounds' 64-bit values, by a 32-bit division when both fit 32 bits: the same
// quotient (a 64-bit division costs a Cortex-M0 ~500 instructions, a 32-bit one ~50). The cone
// and turn-rate quotients always fit: |n_i . m| <= |n_i| |m| < 3 * 16386^2 < 2^30 (Cauchy-Schwarz).
[[nodiscard]] constexpr std::uint64_t div_u64(std::uint64_t a, std::uint64_t b) {
    return ((a | b) >> 32) == 0 ? std::uint64_t(std::uint32_t(a) / std::uint32_t(b)) : a / b;
}
// a / b truncated toward zero (as C++'s /), b > 0: the magnitudes through div_u64.
[[nodiscard]] constexpr std::int64_t div_s64(std::int64_t a, std::int64_t b) {
    const std::uint64_t q = div_u64(a < 0 ? 0 - std::uint64_t(a) : std::uint64_t(a), std::uint64_t(b));
    return a < 0 ? static_cast<std::int64_t>(0 - q) : static_cast<std::int64_t>(q);
}
} // namespace detail


// Whether a segment of L pixels keeps  L^2 * w^2 * W2 / 8 + L * w * W1 / 4 <= budget: the quadratic
// bound above plus a linear one for kinks (the max(0, N.L) clamp at a terminator inside the
// triangle errs by at most L/4 * |slope change| = L/4 * kd * w). w_q16: turn rate, 2^-16 rad per
// pixel (< 2^16); W2, W1 and budget_q8 in 8.8 LSB. Any L >= 1, not only powers of two (the bound
// is the interpolation remainder of a segment of that length). 64-bit: per-triangle setup only.
// segment_fits' two products that do not depend on L, formed once for a search over L.
struct segment_terms {
    std::uint64_t quad, lin;  // sat(w^2 * W2), sat(w * 2^16 * W1): 2^-40 LSB per L^2 * 8, per L * 4
};
[[nodiscard]] constexpr segment_terms make_segment_terms(std::uint32_t w_q16, std::uint64_t w2_q8, std::uint64_t w1_q8) {
    const std::uint64_t w2 = detail::mul_u64(w_q16, w_q16);  // 2^-32 rad^2, < 2^32
    return {detail::sat_mul(w2, w2_q8), detail::sat_mul(std::uint64_t(w_q16) << 16, w1_q8)};
}
[[nodiscard]] constexpr bool segment_fits(std::uint64_t L, const segment_terms& t, std::uint32_t budget_q8) {
    // Both sides in 2^-40 LSB: quadratic term L^2 * w2 * W2 / 8, linear L * w * W1 * 2^16 / 4.
    const std::uint64_t budget = std::uint64_t(budget_q8) << 32;
    const std::uint64_t quad = detail::sat_mul(t.quad, detail::mul_u64(L, L)) / 8;
    const std::uint64_t lin = detail::sat_mul(t.lin, L) / 4;
    return quad <= budget && lin <= budget && quad + lin <= budget;
}
[[nodiscard]] constexpr bool segment_fits(std::uint64_t L, std::uint32_t w_q16, std::uint64_t w2_q8,
                                          std::uint64_t w1_q8, std::uint32_t budget_q8) {
    return segment_fits(L, make_segment_terms(w_q16, w2_q8, w1_q8), budget_q8);
}

// Largest k in [0, k_max] whose segments of 2^k pixels fit (segment_fits). A zero budget gives 0; a
// zero w gives k_max.
[[nodiscard]] constexpr int choose_k(std::uint32_t w_q16, std::uint64_t w2_q8, std::uint64_t w1_q8,
                                     std::uint32_t budget_q8, int k_max) {
    if (k_max <= 0 || budget_q8 == 0) return 0;
    if (w_q16 == 0 || (w2_q8 == 0 && w1_q8 == 0)) return k_max;
    if (w_q16 >= (1u << 16)) return 0;  // a radian per pixel or more
    const segment_terms t = make_segment_terms(w_q16, w2_q8, w1_q8);
    int k = 0;
    while (k < k_max && segment_fits(std::uint64_t(1) << (k + 1), t, budget_q8)) ++k;
    return k;
}

// The longest segment, in pixels (1 .. 2^k_max, any integer), that fits: 2^choose_k refined by a
// binary search below the next power of two (k more segment_fits). The adaptive kernel draws a span
// of n pixels as one segment when n - 1 <= this length, so short spans (most spans of a dense mesh)
// get the longest interpolation the budget allows, not only the longest power of two.
[[nodiscard]] constexpr std::uint32_t choose_length(std::uint32_t w_q16, std::uint64_t w2_q8, std::uint64_t w1_q8,
                                                    std::uint32_t budget_q8, int k_max) {
    const int k = choose_k(w_q16, w2_q8, w1_q8, budget_q8, k_max);
    std::uint32_t lo = 1u << k;  // fits (or k == 0)
    if (k >= k_max) return lo;
    std::uint32_t hi = (2u << k) - 1u;  // 2^(k+1) does not fit; find the largest fitting L in [lo, hi]
    const segment_terms t = make_segment_terms(w_q16, w2_q8, w1_q8);
    while (lo < hi) {
        const std::uint32_t mid = (lo + hi + 1u) / 2u;
        if (segment_fits(mid, t, budget_q8)) lo = mid;
        else hi = mid - 1u;
    }
    return lo;
}

// sqrt(x) for bounds, from math's rsqrt32: x * (1/sqrt(x)) with a 64-bit product, relative error
// about 2^-15 (rsqrt32's 1 LSB of 16 bits); x shifted right by an even amount first to fit 32 bits.
// Setup only (64-bit multiply). Cheap: one CLZ, a table read, one product (rsqrt32's line).
// The shift is the smallest even one that brings x below 2^32, found from the high word in 32 bits
// (the same as stepping by 2 on the 64-bit value, which costs a Cortex-M0 a call per step).
[[nodiscard]] inline std::uint64_t approx_sqrt64(std::uint64_t x) {
    if (x == 0) return 0;
    const std::uint32_t top = static_cast<std::uint32_t>(x >> 32);
    const int sh = top == 0 ? 0 : (bit_length32(top) + 1) & ~1;  // 2..32
    const std::uint32_t y = sh == 0 ? static_cast<std::uint32_t>(x)
                                    : (sh == 32 ? top : (top << (32 - sh)) | (static_cast<std::uint32_t>(x) >> sh));
    const scaled_u16 r = rsqrt32(y);  // 1/sqrt(y) = m * 2^-shift
    const q3d::detail::u64_words p = q3d::detail::mul_32x32(y, r.m);
    const std::uint64_t root = ((std::uint64_t(p.hi) << 32) | p.lo) >> r.shift;  // sqrt(y), shift in [15, 31]
    return root << (sh / 2);
}

// |v|^2 of a vector whose components lie within +-2^31 (exact; 64-bit, setup only).
[[nodiscard]] inline std::uint64_t length3_squared(std::int64_t x, std::int64_t y, std::int64_t z) {
    return std::uint64_t(detail::mul_s64(x, x)) + std::uint64_t(detail::mul_s64(y, y)) + std::uint64_t(detail::mul_s64(z, z));
}

// |v| of a vector of int32-range raw components (about 2^-15 relative error); 64-bit (setup only).
[[nodiscard]] inline std::uint64_t length3(std::int64_t x, std::int64_t y, std::int64_t z) {
    const std::int64_t big = std::int64_t(1) << 31;
    const bool shift = x >= big || x <= -big || y >= big || y <= -big || z >= big || z <= -big;
    if (shift) { x /= 4; y /= 4; z /= 4; }  // keeps the sum of squares below 2^64
    const std::uint64_t s = std::uint64_t(detail::mul_s64(x, x)) + std::uint64_t(detail::mul_s64(y, y)) +
                            std::uint64_t(detail::mul_s64(z, z));
    return approx_sqrt64(s) << (shift ? 2 : 0);
}

// The turn rate of the interpolated normal over a triangle, 2^-16 rad/pixel (saturated at 2^16):
// dn = the per-pixel normal step along x (q2_14 << 16, as in span::dv); nmin (q2_14 units) a lower
// bound of |N| over the triangle, here min_i(n_i . m) for m the unit mean of the vertex normals n_i
// (N is a convex combination of them), as make_cone finds it (normal_cone::nmin); 0 or less means
// the normal may pass through zero.
[[nodiscard]] inline std::uint32_t normal_turn_rate(const std::int32_t dn[3], std::int64_t nmin) {
    if (nmin <= 0) return 1u << 16;
    const std::uint64_t d = length3(dn[0], dn[1], dn[2]);             // 2^-30 units
    const std::uint64_t w = detail::div_u64(d, std::uint64_t(nmin));  // (d/2^30)/(nmin/2^14) in 2^-16 units
    return w >= (1u << 16) ? (1u << 16) : static_cast<std::uint32_t>(w);
}

// The turn rate of the direction towards a point at distance >= dist_min (position units) when the
// surface point moves by dp per pixel (position units << 16), 2^-16 rad/pixel, saturated at 2^16.
[[nodiscard]] inline std::uint32_t point_turn_rate(const std::int32_t dp[3], std::uint64_t dist_min) {
    if (dist_min == 0) return 1u << 16;
    const std::uint64_t w = detail::div_u64(length3(dp[0], dp[1], dp[2]), dist_min);
    return w >= (1u << 16) ? (1u << 16) : static_cast<std::uint32_t>(w);
}

// The cone that holds every normalised interpolated normal of a triangle: axis m = n0 + n1 + n2 and
// half-angle r with cos r = min_i(n_i . m^) (each N is a convex combination of the n_i). q2_14 units.
struct normal_cone {
    std::int64_t m[3]{};
    std::uint64_t mlen = 0;
    std::int64_t nmin = 0;              // min_i(n_i . m^), q14, truncated: normal_turn_rate's |N|min
    std::int64_t cos_r = 0, sin_r = 0;  // q14
    bool valid = false;                 // false: the normal may pass through zero (no bound)
};

// sqrt(1 - c^2) in q14, rounded up (the cone bounds use it as an upper bound of a sine).
[[nodiscard]] inline std::int64_t sin_of_cos14(std::int64_t c) {
    const std::int64_t s2 = std::int64_t(16384) * 16384 - detail::mul_s64(c, c);
    return s2 <= 0 ? 0 : std::int64_t(approx_sqrt64(std::uint64_t(s2))) + 1;  // rounded up: an upper bound
}

[[nodiscard]] inline normal_cone make_cone(const std::int32_t n0[3], const std::int32_t n1[3], const std::int32_t n2[3]) {
    normal_cone c{};
    for (int i = 0; i < 3; ++i) c.m[i] = std::int64_t(n0[i]) + n1[i] + n2[i];
    c.mlen = length3(c.m[0], c.m[1], c.m[2]);
    if (c.mlen == 0) return c;
    auto along = [&](const std::int32_t n[3]) {
        return detail::div_s64(detail::dot3(n, c.m), std::int64_t(c.mlen));
    };
    const std::int64_t a0 = along(n0), a1 = along(n1), a2 = along(n2);
    std::int64_t lo = a1 < a0 ? a1 : a0;
    lo = a2 < lo ? a2 : lo;
    c.nmin = lo;
    lo -= 4;  // |n_i| may exceed 1 by 2 q14 units; the divisions and |m| round
    if (lo <= 0) return c;
    c.cos_r = lo > 16384 ? 16384 : lo;
    c.sin_r = sin_of_cos14(c.cos_r);
    c.valid = true;
    return c;
}

// The largest and smallest u . N over the cone widened by delta (q14 radians, for a u that itself
// turns over the triangle), u a q2_14 unit vector; q14. Exact spherical bounds cos(theta -+ r').
struct dot_range {
    std::int64_t lo = -16384, hi = 16384;
};

[[nodiscard]] inline dot_range dot_over_cone(const normal_cone& c, const vec3_n& u, std::int64_t delta_q14) {
    dot_range r{};
    if (!c.valid || delta_q14 >= 8192) return r;  // no cone, or u turns by half a radian or more
    const std::int64_t cd = 16384 - detail::mul_s64(delta_q14, delta_q14) / 32768, sd = delta_q14;  // cos, sin of delta (bounds)
    const std::int64_t cr = (detail::mul_s64(c.cos_r, cd) - detail::mul_s64(c.sin_r, sd)) / 16384;                   // cos(r + delta)
    const std::int64_t sr = c.sin_r + detail::mul_s64(c.cos_r, sd) / 16384 + 1;  // >= sin(r + delta): hi up, lo down
    if (cr <= 0) return r;  // the widened cone reaches past 90 degrees: no useful bound
    const std::int32_t uv[3] = {u.x.raw(), u.y.raw(), u.z.raw()};
    const std::int64_t cc = detail::div_s64(detail::dot3(uv, c.m), std::int64_t(c.mlen));
    const std::int64_t sc = sin_of_cos14(cc > 16384 ? 16384 : (cc < -16384 ? -16384 : cc));
    // +-2: the truncating divisions above (the bounds must hold, not be nearest).
    r.hi = cc >= cr ? 16384 : (detail::mul_s64(cc, cr) + detail::mul_s64(sc, sr)) / 16384 + 2;  // u inside the cone: the maximum is 1
    const std::int64_t far = (detail::mul_s64(cc, cr) - detail::mul_s64(sc, sr)) / 16384 - 2;   // cos(theta + r'), valid while theta + r' <= pi
    r.lo = cc <= -cr ? -16384 : far;
    r.hi = r.hi > 16384 ? 16384 : r.hi;
    r.lo = r.lo < -16384 ? -16384 : r.lo;
    return r;
}

// The interpolation-error weights of a triangle, per channel c (8.8 LSB), so that a segment of L
// pixels with turn rate w errs, against the exact per-pixel evaluation, by at most
//   err_c(L) = L^2/8 * w^2 * w2[c]  +  L/4 * w * w1[c]  +  fixed[c]
// (the proof is in docs/shading.md, "The segment bound"):
//   w2     the curvature of the smooth part: 37/32 kd (|u''| <= 1.155 w^2; 13/8 when L turns too)
//          per light lit somewhere, plus ks * spec_curvature15 at the largest reachable t = N.H;
//   w1     kinks, i.e. slope changes (a kink of slope change s errs by <= L/4 * s): kd at a terminator
//          (max(0, N.L) where N.L changes sign), ks at N.H = 0 for n = 1 (max(0, t)^1), and the
//          saturation min(255, I) wherever the triangle's upper bound of I reaches 255: there I's
//          whole slope, kd + ks n t^(n-1) per light, is the slope change;
//   fixed  what does not shrink with L: the specular gate ks t^n where N.L < 1/16 may be reached, and twice
//          the evaluation's own noise (the per-pixel value is the formula plus an error e with
//          |e| <= noise, so interpolating between two such values and comparing with a third errs
//          by 2 * noise more): kd * dNL + ks * (n t^(n-1) * dNH + table error) per light, dNL / dNH
//          the error of N.L / N.H from normalize_n and unit_of (q14 units).
// add_light_weights() adds one light, finish_weights() the saturation and the maxima over channels.
// Everything rounds up. 64-bit: per-triangle setup only.
struct light_weights {
    std::uint64_t w2[3]{}, w1[3]{}, fixed[3]{};
    std::uint64_t slope[3]{};  // the largest |dI/dx| / w, for the saturation kink
    std::uint64_t hi[3]{};     // an upper bound of the lights' sum (without ambient), 8.8
};

// Finished: the largest of each term over the channels (err_c(L) <= the same formula with these).
struct error_weights {
    std::uint64_t w2 = 0, w1 = 0, fixed = 0;  // 8.8 LSB
};

// How exact the evaluation is, per light (q14 units of N.L and N.H), and the t^n table's error (1.15).
struct eval_noise {
    std::int64_t nl = 3, nh = 3;
    std::uint64_t table15 = 2;
};

// The error of pow_table::lookup: entries +-0.5, interpolation n(n-1)/8 * 4^-bits, rounding 0.5; 1.15.
[[nodiscard]] constexpr std::uint64_t table_error15(int n, int bits) {
    const std::uint64_t nn = std::uint64_t(n);
    return ((nn * (nn - 1) << 15) >> (2 * bits + 3)) + 2;
}

namespace detail {
// An upper bound of t^n (1.15): pow_unit_int plus 1/64 of itself plus 4 is at least the exact
// value for every t in 0..32768 and n in 0..1024 (checked exhaustively against double; its error is
// up to 44.6 of 1.15, docs/fixed-point.md, but proportional to the value).
[[nodiscard]] constexpr std::uint64_t pow_up15_of(std::uint64_t p) {
    p += p / 64 + 4;
    return p > 32768 ? 32768 : p;
}
[[nodiscard]] constexpr std::uint64_t pow_up15(std::uint64_t t15, std::uint32_t n) {
    return pow_up15_of(pow_unit_int(std::uint32_t(t15 > 32768 ? 32768 : t15), n));
}
} // namespace detail

// spec_curvature15 below from its powers p2 = t^(n-2) (0 when n < 2) and p1 = t^(n-1), 1.15, as that
// function takes them (rounded up or not): spec_powers's entries give the same values without the
// power's squarings.
[[nodiscard]] constexpr std::uint64_t spec_curvature15_of(std::uint64_t t15, int n, bool fixed_vectors,
                                                          std::uint64_t p2, std::uint64_t p1) {
    const std::uint64_t nn = std::uint64_t(n);
    if (!fixed_vectors) {
        const std::uint64_t c = detail::mul_u64(detail::mul_u64(nn, nn - 1), p2) + detail::mul_u64(2 * nn, p1);
        return c < 4 * nn * 32768 ? c : 4 * nn * 32768;
    }
    const std::uint64_t t = t15 > 32768 ? 32768 : t15;
    const std::uint64_t t2 = detail::mul_u64(t, t);
    const bool rising = detail::mul_u64(t2, nn) <= (nn - 2 + (n < 2 ? 2 : 0)) * (std::uint64_t(1) << 30);  // t^2 <= (n-2)/n
    const std::uint64_t first = rising ? (detail::mul_u64(detail::mul_u64(detail::mul_u64(nn, nn - 1), p2), (std::uint64_t(1) << 30) - t2) +
                                          ((std::uint64_t(1) << 30) - 1)) >> 30
                                       : 2 * (nn - 1) * 32768;
    return first + (detail::mul_u64(37 * nn, p1) + 31) / 32;
}

// The curvature weight of t^n over t <= t15 (1.15 in, 1.15 out, nondecreasing in t15; see
// light_weights): with L and H constant over the triangle (directional lights, viewer at infinity)
//   (t^n)'' <= w^2 (n(n-1) t^(n-2) (1 - t^2) + 1.155 n t^(n-1))
// (t' = u'.H <= w sqrt(1 - t^2), |u''| <= 1.155 w^2), whose first term rises up to t^2 = (n-2)/n and
// never exceeds 2(n-1) after; with L or H turning, n(n-1) t^(n-2) + 2n t^(n-1), capped at 4n. `up`:
// t^m rounded up (pow_up15), else pow_unit_int as it is (a lower bound's table).
[[nodiscard]] constexpr std::uint64_t spec_curvature15(std::uint64_t t15, int n, bool fixed_vectors, bool up) {
    auto pw = [&](std::uint32_t m) {
        return up ? detail::pow_up15(t15, m) : std::uint64_t(pow_unit_int(std::uint32_t(t15 > 32768 ? 32768 : t15), m));
    };
    const std::uint64_t p2 = n >= 2 ? pw(std::uint32_t(n - 2)) : 0;
    return spec_curvature15_of(t15, n, fixed_vectors, p2, pw(std::uint32_t(n - 1)));
}

// The powers t^(n-2), t^(n-1) and t^n at t = b / 64 (b = 0..64), pow_unit_int (1.15, at most 32768:
// 16 bits each, exact), prepared once per draw: the adaptive kernel's specular terms at those points
// (spec_curvature15 and the quick tests' terms, adaptive_whole.hpp) are a few products of them.
// 390 bytes of the shader object where the terms themselves took four tables of 65 32-bit entries
// (1,040 bytes of stack); the same values, so the same decisions and pixels.
struct spec_powers {
    std::uint16_t p[3][65]{};  // p[i][b] = t^(n - 2 + i) at t = b * 512 (p[0]: 0 when n < 2)
    int n = 1;

    constexpr void prepare(int shininess) {
        n = shininess;
        for (std::uint32_t b = 0; b <= 64; ++b) {
            const std::uint32_t t15 = b * 512u;
            p[0][b] = n >= 2 ? std::uint16_t(pow_unit_int(t15, std::uint32_t(n - 2))) : std::uint16_t(0);
            p[1][b] = std::uint16_t(pow_unit_int(t15, std::uint32_t(n - 1)));
            p[2][b] = std::uint16_t(pow_unit_int(t15, std::uint32_t(n)));
        }
    }
    // detail::pow_up15(b * 512, n - 2 + i), the power rounded up (i = 0 only when n >= 2).
    [[nodiscard]] constexpr std::uint64_t up(int i, std::uint32_t b) const { return detail::pow_up15_of(p[i][b]); }
    // spec_curvature15(b * 512, n, true, false): the lower bound's weight, not rounded up.
    [[nodiscard]] constexpr std::uint64_t curvature_lo(std::uint32_t b) const {
        return spec_curvature15_of(std::uint64_t(b) * 512u, n, true, p[0][b], p[1][b]);
    }
};

inline void add_light_weights(light_weights& w, dot_range nl, dot_range nh, const std::uint32_t kd[3],
                              const std::uint32_t ks[3], int n, bool specular, const eval_noise& e,
                              bool fixed_vectors) {
    if (nl.hi <= -e.nl) return;  // unlit everywhere, even with the evaluation's error (gate closed too)
    const bool terminator = nl.lo < e.nl;
    const bool ramp = nl.lo < specular_ramp_q14 + e.nl;  // the specular gate may act
    const std::uint64_t nlhi = nl.hi > 0 ? std::uint64_t(nl.hi) : 0;
    const bool spec = specular && nh.hi > -e.nh;
    const std::uint64_t nn = std::uint64_t(n);
    std::uint64_t c15 = 0, p1 = 0, p0 = 0;  // curvature weight, t^(n-1), t^n at the largest t (1.15)
    if (spec) {
        const std::uint64_t t15 = nh.hi > 0 ? std::uint64_t(nh.hi + e.nh) * 2 : 0;
        p1 = detail::pow_up15(t15, std::uint32_t(n - 1));
        p0 = detail::pow_up15(t15, std::uint32_t(n));
        c15 = spec_curvature15(t15, n, fixed_vectors, true);
    }
    // |(u.L)''| <= 1.155 w^2 (37/32) with L fixed; 13/8 when L turns too (|u''| + 2|u'||L'| + |L''|).
    const std::uint64_t dnum = fixed_vectors ? 37 : 52, dden = 32;
    const std::uint64_t nnp1 = detail::mul_u64(nn, p1);  // n t^(n-1), the specular slope (1.15)
    const std::uint64_t nh_noise = detail::mul_u64(nnp1, std::uint64_t(e.nh)) + (e.table15 << 14);
    for (int c = 0; c < 3; ++c) {
        const std::uint64_t d = kd[c], s = spec ? ks[c] : 0;
        w.w2[c] += (detail::mul_u64(d, dnum) + dden - 1) / dden + ((detail::mul_u64(s, c15) + 32767) >> 15);
        if (terminator) w.w1[c] += d;
        if (spec && n == 1 && nh.lo < e.nh) w.w1[c] += s;  // max(0, t)^1: a kink at N.H = 0
        w.slope[c] += d + ((detail::mul_u64(s, nnp1) + 32767) >> 15);
        const std::uint64_t sp0 = detail::mul_u64(s, p0);
        w.hi[c] += (detail::mul_u64(d, nlhi + std::uint64_t(e.nl)) >> 14) + 1 + ((sp0 + 32767) >> 15);
        std::uint64_t noise = ((detail::mul_u64(d, std::uint64_t(e.nl)) + 16383) >> 14) +
                              ((detail::mul_u64(s, nh_noise) + (1ull << 29) - 1) >> 29);
        // The gate g in [0, 1] (evaluate.hpp) where 0 < N.L < 1/16 may be reached: g t^n = t^n - (1 - g) t^n,
        // and (1 - g) t^n, between 0 and t^n, errs by at most t^n's maximum when interpolated.
        if (ramp) w.fixed[c] += (sp0 + 32767) >> 15;
        w.fixed[c] += 2 * noise;
    }
}

// ambient: the lighting's ambient terms (8.16). Adds the saturation kink where I can reach 255, a
// 1/16 LSB allowance for the kernels' own roundings (intensity steps, 8.16 truncations), and takes
// the maxima over the channels.
[[nodiscard]] inline error_weights finish_weights(const light_weights& w, const std::uint32_t ambient[3]) {
    error_weights r{};
    for (int c = 0; c < 3; ++c) {
        const std::uint64_t top = (std::uint64_t(ambient[c]) >> 8) + 1 + w.hi[c] + w.fixed[c];
        const std::uint64_t w1 = w.w1[c] + (top >= 255u * 256u ? w.slope[c] : 0);
        r.w2 = w.w2[c] > r.w2 ? w.w2[c] : r.w2;
        r.w1 = w1 > r.w1 ? w1 : r.w1;
        r.fixed = w.fixed[c] > r.fixed ? w.fixed[c] : r.fixed;
    }
    r.fixed += 16;
    return r;
}

// Level (a) of the adaptive kernel: the whole triangle interpolated (as Gouraud does) from the
// exact lighting at its vertices n0..n2 (q2_14), directional lights and a viewer at infinity. The
// error against the exact per-pixel lighting, 8.8 LSB (UINT64_MAX: no bound), is
//   W2 * w^2 / 6  +  W1 * w / sqrt(3)  +  fixed,    w = max_ij |n_i - n_j| / min |N|
// (docs/shading.md, "The whole-triangle bound"): at a point of barycentrics l_i, the interpolant minus the value is
// sum_i l_i R_i, R_i the Taylor remainder of I along the segment to vertex i, on which N moves by
// n_i - N, so |R_i| <= W2/2 |n_i - N|^2 / |N|min^2 + W1 |n_i - N| / |N|min, and sum_i l_i |n_i - N|^2
// <= (the triangle's circumradius)^2 <= max edge^2 / 3. |N|^2 >= min_ij n_i . n_j (|N|^2 is a convex
// combination of them). The ranges of N.L and N.H are those of the vertices' n_i . L over |N|min
// (n . L is linear over the triangle). Everything rounded up; 64-bit, ~6 dot products per light.
template <int MaxLights>
[[nodiscard]] inline std::uint64_t whole_triangle_error(const lighting<MaxLights>& lt, bool specular,
                                                        const eval_noise& e, const std::int32_t* const n[3]) {
    auto dot = [](const std::int32_t* a, const std::int32_t* b) { return detail::dot3(a, b); };
    std::int64_t g[3][3];
    std::int64_t nmin2 = INT64_MAX;
    for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) {
            g[i][j] = g[j][i] = dot(n[i], n[j]);
            nmin2 = g[i][j] < nmin2 ? g[i][j] : nmin2;
        }
    if (nmin2 < (std::int64_t(1) << 26)) return UINT64_MAX;  // |N| may drop below 1/2: no bound
    std::int64_t d2 = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
            const std::int64_t d = g[i][i] + g[j][j] - 2 * g[i][j];
            d2 = d > d2 ? d : d2;
        }
    const std::int64_t nmin = std::int64_t(approx_sqrt64(std::uint64_t(nmin2))) - 1;  // q14, rounded down
    const std::uint64_t w = approx_sqrt64((std::uint64_t(d2) << 32) / std::uint64_t(nmin2)) + 1;  // 2^-16
    if (w >= (1u << 16)) return UINT64_MAX;
    // u . X over the triangle from the vertex values x_i = n_i . X (2.28): within [min, max] / |N|, |N| in
    // [nmin, 16386] (|n_i| <= 1 + 2^-13).
    auto range = [&](const vec3_n& x) {
        const std::int32_t xv[3] = {x.x.raw(), x.y.raw(), x.z.raw()};
        std::int64_t lo = INT64_MAX, hi = INT64_MIN;
        for (int i = 0; i < 3; ++i) {
            const std::int64_t d = dot(n[i], xv);
            lo = d < lo ? d : lo;
            hi = d > hi ? d : hi;
        }
        dot_range r;
        r.hi = hi >= 0 ? detail::div_s64(hi + nmin - 1, nmin) + 1 : detail::div_s64(hi, 16386) + 1;
        r.lo = lo >= 0 ? detail::div_s64(lo, 16386) - 1 : detail::div_s64(lo, nmin) - 1;
        r.hi = r.hi > 16384 ? 16384 : r.hi;
        r.lo = r.lo < -16384 ? -16384 : r.lo;
        return r;
    };
    light_weights lw{};
    for (int i = 0; i < lt.dir_count; ++i) {
        const light_term& t = lt.dir[i];
        add_light_weights(lw, range(t.l), range(t.h), t.kd, t.ks, lt.shininess, specular, e, true);
    }
    const error_weights ew = finish_weights(lw, lt.ambient);
    // W2 w^2 / 6 and W1 w * 37/64 (>= 1/sqrt 3), w in 2^-16: 8.8 LSB, rounded up.
    const std::uint64_t quad = detail::ceil_div_6_2_32(detail::sat_mul(detail::mul_u64(w, w), ew.w2));
    const std::uint64_t lin = (detail::sat_mul(detail::mul_u64(w, 37), ew.w1) + (std::uint64_t(64) << 16) - 1) / (std::uint64_t(64) << 16);
    return quad + lin + ew.fixed;
}

} // namespace q3d::shade
