// q3d/shade/adaptive_split.hpp - a second bound of level (a) (the whole triangle interpolated from its
// exact vertex lighting, adaptive_shader.hpp), tighter where the curvature bound is loosest: near
// a highlight, where t^n's curvature at the largest reachable t is far above its mean over the
// triangle. For triangles lit over their whole normal cone (no terminator) that cannot saturate.
//
// Per light, with vertex normals n_i (|n_i| within 2^-12 of 1), N = sum l_i n_i, u = N / |N|:
//   diffuse   D = sum l_i (n_i.L)/|n_i| - u.L     specular  S = sum l_i h(n_i.H/|n_i|) - h(u.H)
// (h(t) = max(0, t)^n, convex and nondecreasing). The exact identity
//   |N|^2 = sum l_i |n_i|^2 - sum_{i<j} l_i l_j |n_i - n_j|^2 >= min|n_i|^2 - max|n_i - n_j|^2 / 3
// bounds 1/|N| by r; with k_R = r max|n_i| (>= 1) and k_G = max|n_i| / min|n_i| (<= 1 + 2^-10):
//   -a (k_R - 1) <= D <= a (k_G - 1)                           a >= max_i n_i.L / |n_i|
//   -h(b)(k_R^n - 1) <= S <= C + h(b)(k_G^n - 1)               b >= max_i n_i.H / |n_i|
// where C is the interpolation error of h over the range of the n_i.H / |n_i| (Jensen for the
// lower side, the chord of a convex function for the upper: C <= range^2 / 8 * n(n-1) b^(n-2)).
// The two sides have opposite signs, so per channel
//   |error| <= max(sum kd a (k_R - 1) + ks h(b)(k_R^n - 1),  sum ks (C + h(b)(k_G^n - 1)) + kd a (k_G - 1))
// plus the evaluation noise and roundings (the caller's fixed term). The curvature bound adds the
// curvature of both parts at their worst t instead; this one weighs the normalisation by the
// triangle's own N.L and t^n. Measured slack: docs/shading.md, "Slack of the level (a) bound".
// ~6 t^n and 2 divisions a triangle (a Cortex-M0: ~1,000 instructions with one light).
#pragma once
#include <cstdint>

#include "q3d/shade/adaptive.hpp"
#include "q3d/shade/setup.hpp"

namespace q3d::shade {

namespace detail {
// A lower bound of t^n (1.15): pow_unit_int less 1/64 of itself and 4, never below 0 (checked against
// double for every t15 in 0..32768 and n in 0..1024, tests/shade/test_adaptive_whole.cpp).
[[nodiscard]] constexpr std::uint64_t pow_dn15(std::uint64_t t15, std::uint32_t n) {
    const std::uint64_t p = pow_unit_int(std::uint32_t(t15 > 32768 ? 32768 : t15), n);
    const std::uint64_t off = p / 64 + 4;
    return p > off ? p - off : 0;
}
// The chord bound C = max over [lo, hi] of chord(t) - h(t), h(t) = max(0, t)^n (n >= 2, convex and
// nondecreasing), 1.15, from above, by one node at m = lo + floor(range / 2): with P the broken line
// through lo, m, hi, chord - h = (chord - P) + (P - h), where chord - P is a tent whose top, at m, is
// chord(m) - h(m) <= (h(lo) + h(hi)) / 2 - h(m) (m lies at or left of the middle, h(hi) >= h(lo)),
// and P - h <= half^2 / 8 * h''(hi) on either piece (half = ceil(range / 2): h'' is nondecreasing).
// So C <= that top + a quarter of the one-piece bound, and the top is the exact gap at m rather than
// the curvature at the far end: near a highlight t^n's curvature at hi is many times its mean over
// [lo, hi]. h_hi: h(hi) from above; curv: n(n-1) hi^(n-2) from above, 1.15 (as the caller has them).
[[nodiscard]] inline std::uint64_t chord_gap_by_halves(std::int32_t lo, std::int32_t hi, std::uint64_t h_hi,
                                                       std::uint64_t curv, std::uint32_t n) {
    const std::int32_t m = lo + (hi - lo) / 2;
    const std::uint64_t h_lo = lo > 0 ? pow_up15(std::uint64_t(lo), n) : 0;
    const std::uint64_t h_m = m > 0 ? pow_dn15(std::uint64_t(m), n) : 0;
    const std::uint64_t mean = (h_lo + h_hi + 1) / 2;
    const std::uint64_t top = mean > h_m ? mean - h_m : 0;
    const std::uint64_t half = std::uint64_t(hi - lo + 1) / 2;
    const std::uint64_t c = sat_mul(mul_u64(half, half), curv);
    if (c >= (std::uint64_t(1) << 63)) return UINT64_MAX;  // saturated: no bound
    return top + ((c + (std::uint64_t(1) << 33) - 1) >> 33);
}
// The largest value over the triangle of sum_{i<j} l_i l_j |n_i - n_j|^2 (l its barycentrics), 2.28
// from above, from the squared edge lengths e2 (2.28, each < 2^28): that sum is sum_i l_i |n_i - N|^2
// for N = sum_i l_i n_i, whose largest value is the square of the smallest circle enclosing the
// three normals. For a right or obtuse triangle that is half the longest edge, z / 4; for an acute
// one the circumradius, z / (4 - t) with t = 4 cos^2 of the largest angle = (x + y - z)^2 / (x y)
// in [0, 1] (that angle is 60-90 degrees). t is bracketed by sixteenths (products and compares, no
// division but the last): z 16 / (64 - j) for the least j with 16 (x + y - z)^2 <= j x y. At most
// z / 3 (j = 16: Jung's bound, which the split bound used before) and at least z / 4; within
// 1/(64 - j) < 2.1 % of the exact radius^2 above it.
[[nodiscard]] inline std::int32_t enclosing_radius2(const std::int32_t e2[3]) {
    std::uint32_t x = std::uint32_t(e2[0]), y = std::uint32_t(e2[1]), z = std::uint32_t(e2[2]);
    if (x > z) { const std::uint32_t t = x; x = z; z = t; }
    if (y > z) { const std::uint32_t t = y; y = z; z = t; }
    const std::int64_t u = std::int64_t(x) + y - z;
    if (u <= 0) return std::int32_t((z + 3) / 4);
    const std::uint64_t u16 = mul_u64(std::uint32_t(u), std::uint32_t(u)) * 16, xy = mul_u64(x, y);
    std::uint64_t jxy = xy;
    std::uint32_t j = 1;
    while (j < 16 && u16 > jxy) {
        jxy += xy;
        ++j;
    }
    return std::int32_t((z * 16 + (64 - j) - 1) / (64 - j));
}
} // namespace detail

// What level (a)'s quick tests (adaptive_whole.hpp, whose measure_whole fills it) and the split bound
// read of a mesh triangle (vertex normals n_i, q2_14 raw), 2.28 values, exact: the same integers
// whole_triangle_error forms in 64 bits.
// No initialisers (a memset per triangle on the Cortex-M0): measure_whole writes every field, the
// per-light ones for k < dir_count, which is all any reader looks at, before it returns true.
template <int MaxLights>
struct whole_geometry {
    std::int32_t e2[3];  // |n_j - n_k|^2 for the edge opposite vertex i = 0, 1, 2
    std::int32_t d2;     // max_ij |n_i - n_j|^2
    std::int32_t nmin2;  // min_ij n_i . n_j (i = j included, as whole_triangle_error takes it)
    std::int32_t gmin, gmax;  // min_i, max_i |n_i|^2
    std::int32_t lmin[MaxLights], lmax[MaxLights], hmin[MaxLights], hmax[MaxLights];  // over i: n_i . L, n_i . H
};

// The bound above, 8.8 LSB, without the noise (UINT64_MAX: it does not apply), from g (measure_whole,
// adaptive_whole.hpp). lit[k]: light k is lit at every point (the caller checked N.L's range), else
// unlit everywhere (no term). The caller has also ruled out saturation.
template <int MaxLights>
[[nodiscard]] inline std::uint64_t whole_split_error(const lighting<MaxLights>& lt, bool specular,
                                                     const whole_geometry<MaxLights>& g, const bool* lit) {
    const std::int32_t *lmax = g.lmax, *hmin = g.hmin, *hmax = g.hmax;
    constexpr std::int32_t unit = 1 << 28, slack = 1 << 17;  // |n_i|^2 within 2^-11 of 1
    if (g.gmin < unit - slack || g.gmax > unit + slack || (specular && (lt.shininess < 2 || lt.shininess > 1024)))
        return UINT64_MAX;
    // |N|^2 = sum l_i |n_i|^2 - sum_{i<j} l_i l_j |n_i - n_j|^2 >= gmin - the enclosing radius^2, at
    // least 1/2 (which needs d2 < 2^28, as enclosing_radius2 does).
    if (g.d2 >= (1 << 28)) return UINT64_MAX;
    const std::int32_t n2 = g.gmin - detail::enclosing_radius2(g.e2) - 1;
    if (n2 < (1 << 27)) return UINT64_MAX;
    // 1 / k_R = sqrt(n2 / gmax) >= sqrt(n2) / (2^14 (1 + 2^-12)), and approx_sqrt64 is at most 2^-15.40
    // above the root (rsqrt32's bound; its truncation only lowers it): q = 1 / k_R in 1.15 from below.
    const std::uint32_t root2 = 2 * std::uint32_t(approx_sqrt64(std::uint64_t(n2)));
    std::uint32_t q = root2 - (root2 >> 11) - 2;
    q = q > 32768 ? 32768 : q;
    const std::uint32_t n = std::uint32_t(lt.shininess);
    // k_R - 1 and k_R^n - 1 as 1.15, rounded up: (1 - q) / q, (1 - q^n) / q^n.
    const std::uint32_t fd = ((32768 - q) * 32768 + q - 1) / q;
    std::uint32_t fs = 0;
    if (specular) {
        const std::uint32_t p = std::uint32_t(detail::pow_dn15(q, n));
        if (p == 0) return UINT64_MAX;
        fs = ((32768 - p) * 32768u + p - 1) / p;
    }
    std::uint64_t neg[3] = {0, 0, 0}, pos[3] = {0, 0, 0};
    for (int k = 0; k < lt.dir_count; ++k) {
        if (!lit[k]) continue;
        const light_term& t = lt.dir[k];
        // max_i n_i.X / |n_i| <= x (1 + 2^-11) in 1.15, rounded up.
        const std::uint32_t a = std::uint32_t((lmax[k] >> 13) + (lmax[k] >> 24) + 2);
        std::uint64_t hb = 0, cb = 0;  // h(b) from above; C (1.15)
        if (specular && hmax[k] > 0) {
            const std::int32_t hi = (hmax[k] >> 13) + (hmax[k] >> 24) + 2;
            if (hi > 32768) return UINT64_MAX;  // N.H may pass 1: t^n's table ends there
            const std::int32_t lo = hmin[k] >= 0 ? (hmin[k] >> 13) - (hmin[k] >> 25) - 1 : (hmin[k] >> 13) + (hmin[k] >> 24) - 1;
            const std::uint64_t range = std::uint64_t(hi - lo);
            hb = detail::pow_up15(std::uint64_t(hi), n);
            const std::uint64_t curv = detail::mul_u64(std::uint64_t(n) * (n - 1), detail::pow_up15(std::uint64_t(hi), n - 2));
            const std::uint64_t c = detail::sat_mul(detail::mul_u64(range, range), curv);
            if (c >= (std::uint64_t(1) << 63)) return UINT64_MAX;  // saturated: no bound (wider than clean() admits)
            cb = (c + (std::uint64_t(1) << 33) - 1) >> 33;
            const std::uint64_t halves = detail::chord_gap_by_halves(lo, hi, hb, curv, n);
            cb = halves < cb ? halves : cb;
        }
        for (int c = 0; c < 3; ++c) {
            const std::uint64_t kd = t.kd[c], ks = t.ks[c];
            neg[c] += (detail::sat_mul(kd * a, fd) + (1u << 30) - 1) >> 30;
            pos[c] += (kd >> 10) + 1;  // kd a (1 - 1/k_G) with a <= 1.001, 1 - 1/k_G <= 2^-11: a 2x margin
            if (hb == 0 && cb == 0) continue;
            const std::uint64_t kh = ks * hb;  // 8.8 x 1.15
            neg[c] += (detail::sat_mul(kh, fs) + (1u << 30) - 1) >> 30;
            // ks h(b) (k_G^n - 1) <= ks h(b) 3n / 2^10 (k_G^n <= e^(n / 1024) < 1 + 3n / 2^10 for n <= 1024).
            pos[c] += ((detail::sat_mul(kh, 3u * n) + (1u << 25) - 1) >> 25) + ((ks * cb + 32767) >> 15);
        }
    }
    std::uint64_t most = 0;
    for (int c = 0; c < 3; ++c) {
        const std::uint64_t e = neg[c] > pos[c] ? neg[c] : pos[c];
        most = e > most ? e : most;
    }
    return most;
}

} // namespace q3d::shade
