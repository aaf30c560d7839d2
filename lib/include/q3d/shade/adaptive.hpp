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

#include "q3d/math/isqrt.hpp"
#include "q3d/math/pow.hpp"
#include "q3d/math/rsqrt.hpp"
#include "q3d/shade/setup.hpp"

namespace q3d::shade {

inline constexpr int max_segment_k = 8;  // segments of at most 256 pixels

namespace detail {
// a * b saturated at 2^63 (setup arithmetic).
[[nodiscard]] constexpr std::uint64_t sat_mul(std::uint64_t a, std::uint64_t b) {
    constexpr std::uint64_t cap = std::uint64_t(1) << 63;
    if (a == 0 || b == 0) return 0;
    return a > cap / b ? cap : a * b;
}
} // namespace detail


// Whether a segment of L pixels keeps  L^2 * w^2 * W2 / 8 + L * w * W1 / 4 <= budget: the quadratic
// bound above plus a linear one for kinks (the max(0, N.L) clamp at a terminator inside the
// triangle errs by at most L/4 * |slope change| = L/4 * kd * w). w_q16: turn rate, 2^-16 rad per
// pixel (< 2^16); W2, W1 and budget_q8 in 8.8 LSB. Any L >= 1, not only powers of two (the bound
// is the interpolation remainder of a segment of that length). 64-bit: per-triangle setup only.
[[nodiscard]] constexpr bool segment_fits(std::uint64_t L, std::uint32_t w_q16, std::uint64_t w2_q8,
                                          std::uint64_t w1_q8, std::uint32_t budget_q8) {
    const std::uint64_t w2 = std::uint64_t(w_q16) * w_q16;  // 2^-32 rad^2, < 2^32
    // Both sides in 2^-40 LSB: quadratic term L^2 * w2 * W2 / 8, linear L * w * W1 * 2^16 / 4.
    const std::uint64_t budget = std::uint64_t(budget_q8) << 32;
    const std::uint64_t quad = detail::sat_mul(detail::sat_mul(w2, w2_q8), L * L) / 8;
    const std::uint64_t lin = detail::sat_mul(detail::sat_mul(std::uint64_t(w_q16) << 16, w1_q8), L) / 4;
    return quad <= budget && lin <= budget && quad + lin <= budget;
}

// Largest k in [0, k_max] whose segments of 2^k pixels fit (segment_fits). A zero budget gives 0; a
// zero w gives k_max.
[[nodiscard]] constexpr int choose_k(std::uint32_t w_q16, std::uint64_t w2_q8, std::uint64_t w1_q8,
                                     std::uint32_t budget_q8, int k_max) {
    if (k_max <= 0 || budget_q8 == 0) return 0;
    if (w_q16 == 0 || (w2_q8 == 0 && w1_q8 == 0)) return k_max;
    if (w_q16 >= (1u << 16)) return 0;  // a radian per pixel or more
    int k = 0;
    while (k < k_max && segment_fits(std::uint64_t(1) << (k + 1), w_q16, w2_q8, w1_q8, budget_q8)) ++k;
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
    while (lo < hi) {
        const std::uint32_t mid = (lo + hi + 1u) / 2u;
        if (segment_fits(mid, w_q16, w2_q8, w1_q8, budget_q8)) lo = mid;
        else hi = mid - 1u;
    }
    return lo;
}

// sqrt(x) for bounds, from math's rsqrt32: x * (1/sqrt(x)) with a 64-bit product, relative error
// about 2^-15 (rsqrt32's 1 LSB of 16 bits); x shifted right by an even amount first to fit 32 bits.
// Setup only (64-bit multiply). Cheap: one CLZ, a table read, a Newton step.
[[nodiscard]] inline std::uint64_t approx_sqrt64(std::uint64_t x) {
    if (x == 0) return 0;
    int sh = 0;
    while ((x >> sh) > 0xFFFFFFFFu) sh += 2;
    const std::uint32_t y = static_cast<std::uint32_t>(x >> sh);
    const scaled_u16 r = rsqrt32(y);  // 1/sqrt(y) = m * 2^-shift
    const std::uint64_t root = (std::uint64_t(y) * r.m) >> r.shift;  // sqrt(y), shift in [15, 31]
    return root << (sh / 2);
}

// |v| of a vector of int32-range raw components (about 2^-15 relative error); 64-bit (setup only).
[[nodiscard]] inline std::uint64_t length3(std::int64_t x, std::int64_t y, std::int64_t z) {
    const std::int64_t big = std::int64_t(1) << 31;
    const bool shift = x >= big || x <= -big || y >= big || y <= -big || z >= big || z <= -big;
    if (shift) { x /= 4; y /= 4; z /= 4; }  // keeps the sum of squares below 2^64
    const std::uint64_t s = std::uint64_t(x * x) + std::uint64_t(y * y) + std::uint64_t(z * z);
    return approx_sqrt64(s) << (shift ? 2 : 0);
}

// The turn rate of the interpolated normal over a triangle, 2^-16 rad/pixel (saturated at 2^16):
// dn = the per-pixel normal step along x (q2_14 << 16, as in span::dv); n0..n2 the vertex normals
// (q2_14 raw). |N| over the triangle is at least min_i(n_i . m) for m the unit mean of the n_i
// (N is a convex combination of them), and 0 or less means the normal may pass through zero.
[[nodiscard]] inline std::uint32_t normal_turn_rate(const std::int32_t dn[3], const std::int32_t n0[3],
                                                       const std::int32_t n1[3], const std::int32_t n2[3]) {
    const std::int64_t m[3] = {std::int64_t(n0[0]) + n1[0] + n2[0], std::int64_t(n0[1]) + n1[1] + n2[1],
                               std::int64_t(n0[2]) + n1[2] + n2[2]};
    const std::uint64_t mlen = length3(m[0], m[1], m[2]);  // q2_14 units
    if (mlen == 0) return 1u << 16;
    auto along = [&](const std::int32_t n[3]) { return std::int64_t(n[0]) * m[0] + std::int64_t(n[1]) * m[1] + std::int64_t(n[2]) * m[2]; };
    std::int64_t lo = along(n0);
    lo = along(n1) < lo ? along(n1) : lo;
    lo = along(n2) < lo ? along(n2) : lo;
    if (lo <= 0) return 1u << 16;
    const std::uint64_t nmin = std::uint64_t(lo) / mlen;  // q2_14 units, <= 16384
    if (nmin == 0) return 1u << 16;
    const std::uint64_t d = length3(dn[0], dn[1], dn[2]);  // 2^-30 units
    const std::uint64_t w = d / nmin;                      // (d/2^30)/(nmin/2^14) in 2^-16 units
    return w >= (1u << 16) ? (1u << 16) : static_cast<std::uint32_t>(w);
}

// The turn rate of the direction towards a point at distance >= dist_min (position units) when the
// surface point moves by dp per pixel (position units << 16), 2^-16 rad/pixel, saturated at 2^16.
[[nodiscard]] inline std::uint32_t point_turn_rate(const std::int32_t dp[3], std::uint64_t dist_min) {
    if (dist_min == 0) return 1u << 16;
    const std::uint64_t w = length3(dp[0], dp[1], dp[2]) / dist_min;
    return w >= (1u << 16) ? (1u << 16) : static_cast<std::uint32_t>(w);
}

// The cone that holds every normalised interpolated normal of a triangle: axis m = n0 + n1 + n2 and
// half-angle r with cos r = min_i(n_i . m^) (each N is a convex combination of the n_i). q2_14 units.
struct normal_cone {
    std::int64_t m[3]{};
    std::uint64_t mlen = 0;
    std::int64_t cos_r = 0, sin_r = 0;  // q14
    bool valid = false;                 // false: the normal may pass through zero (no bound)
};

[[nodiscard]] inline std::int64_t sin_of_cos14(std::int64_t c) {
    const std::int64_t s2 = std::int64_t(16384) * 16384 - c * c;
    return s2 <= 0 ? 0 : std::int64_t(approx_sqrt64(std::uint64_t(s2)));
}

[[nodiscard]] inline normal_cone make_cone(const std::int32_t n0[3], const std::int32_t n1[3], const std::int32_t n2[3]) {
    normal_cone c{};
    for (int i = 0; i < 3; ++i) c.m[i] = std::int64_t(n0[i]) + n1[i] + n2[i];
    c.mlen = length3(c.m[0], c.m[1], c.m[2]);
    if (c.mlen == 0) return c;
    auto along = [&](const std::int32_t n[3]) {
        return (std::int64_t(n[0]) * c.m[0] + std::int64_t(n[1]) * c.m[1] + std::int64_t(n[2]) * c.m[2]) /
               std::int64_t(c.mlen);
    };
    std::int64_t lo = along(n0);
    lo = along(n1) < lo ? along(n1) : lo;
    lo = along(n2) < lo ? along(n2) : lo;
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
    const std::int64_t cd = 16384 - (delta_q14 * delta_q14) / 32768, sd = delta_q14;  // cos, sin of delta (bounds)
    const std::int64_t cr = (c.cos_r * cd - c.sin_r * sd) / 16384;                    // cos(r + delta)
    const std::int64_t sr = (c.sin_r * cd + c.cos_r * sd) / 16384;
    if (cr <= 0) return r;  // the widened cone reaches past 90 degrees: no useful bound
    const std::int64_t cc = (std::int64_t(u.x.raw()) * c.m[0] + std::int64_t(u.y.raw()) * c.m[1] +
                             std::int64_t(u.z.raw()) * c.m[2]) / std::int64_t(c.mlen);
    const std::int64_t sc = sin_of_cos14(cc > 16384 ? 16384 : (cc < -16384 ? -16384 : cc));
    r.hi = cc >= cr ? 16384 : (cc * cr + sc * sr) / 16384;  // u inside the cone: the maximum is 1
    const std::int64_t far = (cc * cr - sc * sr) / 16384;    // cos(theta + r'), valid while theta + r' <= pi
    r.lo = cc <= -cr ? -16384 : far;
    return r;
}

// The interpolation-error weights of one light over one triangle (8.8 LSB; see choose_k): w2 for the
// curvature, w1 for the terminator's kink. nl: the range of N.L, nh: of N.H over the triangle.
// jump: the largest step of the specular gate at N.L = 0 inside the triangle (a segment across it
// errs by up to that much, so a jump above the budget forces k = 0).
struct light_weights {
    std::uint64_t w2 = 0, w1 = 0, jump = 0;  // 8.8 LSB
};

inline void add_light_weights(light_weights& w, dot_range nl, dot_range nh, std::uint32_t kd, std::uint32_t ks,
                                 int n, bool specular) {
    if (nl.hi <= 0) return;  // unlit everywhere: the light adds nothing (its highlight is gated too)
    w.w2 += (std::uint64_t(kd) * 13 + 7) / 8;
    const bool kink = nl.lo < 0;
    if (kink) w.w1 += kd;
    if (!specular || ks == 0 || nh.hi <= 0) return;
    const std::uint64_t t15 = std::uint64_t(nh.hi) * 2;  // q14 -> 1.15
    const std::uint64_t nn = std::uint64_t(n);
    // n(n-1) t^(n-2) + 2n t^(n-1), in 1.15, capped at 4n.
    const std::uint64_t p2 = n >= 2 ? pow_unit_int(std::uint32_t(t15), std::uint32_t(n - 2)) : 0;
    const std::uint64_t p1 = pow_unit_int(std::uint32_t(t15), std::uint32_t(n - 1));
    std::uint64_t c15 = nn * (nn - 1) * p2 + 2 * nn * p1;
    c15 = c15 < 4 * nn * 32768 ? c15 : 4 * nn * 32768;
    w.w2 += (std::uint64_t(ks) * c15) >> 15;
    if (kink) w.jump += (std::uint64_t(ks) * pow_unit_int(std::uint32_t(t15), std::uint32_t(n))) >> 15;
}

} // namespace q3d::shade
