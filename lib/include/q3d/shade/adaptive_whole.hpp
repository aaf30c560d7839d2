// q3d/shade/adaptive_whole.hpp - the quick tests of level (a) (adaptive_shader.hpp): from a dozen
// 32-bit dot products of a mesh triangle's vertex normals, whether interpolating it whole certainly
// cannot keep the budget (a lower bound of whole_triangle_error), certainly can (an upper bound of
// it), or only whole_triangle_error can tell. Directional lights, a viewer at infinity.
//
// Why: whole_triangle_error costs a Cortex-M0 ~4,000 instructions a triangle (a 64-bit division,
// two square roots, four range divisions and four t^n a light); the upper test ~500, from per-draw
// tables of the t^n terms at t = b / 64 (b = 0..64). Every quantity of the upper test is at least the
// full bound's (the proof is below, each step with its inequality), so it says "fits" only where
// whole_triangle_error does too: no decision, so no pixel, changes; triangles it cannot settle take
// the full bound as before. tests/shade/test_adaptive_whole.cpp checks upper >= full on random
// triangles and the tables' monotonicity; docs/shading.md, "The whole-triangle bound".
#pragma once
#include <cstdint>

#include "q3d/shade/adaptive.hpp"
#include "q3d/shade/adaptive_split.hpp"
#include "q3d/shade/setup.hpp"

namespace q3d::shade {

namespace detail {
// a . b in 32 bits, inline (as a lambda GCC -Os calls it: ~13 instructions a call on a Cortex-M0).
[[nodiscard, gnu::always_inline]] inline std::int32_t dot3_32(const std::int32_t* a, const std::int32_t* b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
} // namespace detail

// The dot products of whole_geometry in 32 bits. False (nothing measured) unless every |n_i| <= 16386
// (unit q2_14 normals, as the vertex stage makes them), which keeps every partial sum below 2^31
// (Cauchy-Schwarz: |a . b| <= |a| |b| for the leading components too).
template <int MaxLights>
[[nodiscard]] inline bool measure_whole(const lighting<MaxLights>& lt, const std::int32_t* const n[3],
                                        whole_geometry<MaxLights>& g) {
    constexpr std::uint32_t unit_max = 16386u * 16386u;
    if ((detail::max_bits3(n[0]) | detail::max_bits3(n[1]) | detail::max_bits3(n[2])) >= (1u << 15)) return false;
    auto dot = detail::dot3_32;
    // |n_i|^2 as uint32 (each square < 2^30, so the sum cannot wrap), checked before the signed sums.
    auto square = [](const std::int32_t* a) {
        return std::uint32_t(a[0] * a[0]) + std::uint32_t(a[1] * a[1]) + std::uint32_t(a[2] * a[2]);
    };
    const std::uint32_t s0 = square(n[0]), s1 = square(n[1]), s2 = square(n[2]);
    if (s0 > unit_max || s1 > unit_max || s2 > unit_max) return false;
    // Straight-line, in locals: GCC -Os keeps loops over g's fields as stores through the pointer.
    const std::int32_t g00 = std::int32_t(s0), g11 = std::int32_t(s1), g22 = std::int32_t(s2);
    const std::int32_t g01 = dot(n[0], n[1]), g02 = dot(n[0], n[2]), g12 = dot(n[1], n[2]);
    auto lesser = [](std::int32_t a, std::int32_t b) { return a < b ? a : b; };
    auto greater = [](std::int32_t a, std::int32_t b) { return a > b ? a : b; };
    g.nmin2 = lesser(lesser(lesser(g00, g11), lesser(g22, g01)), lesser(g02, g12));
    g.e2[0] = g11 + g22 - 2 * g12;  // each <= 4 * 16386^2 < 2^31
    g.e2[1] = g00 + g22 - 2 * g02;
    g.e2[2] = g00 + g11 - 2 * g01;
    g.d2 = greater(greater(g.e2[0], g.e2[1]), g.e2[2]);
    g.gmin = lesser(lesser(g00, g11), g22);
    g.gmax = greater(greater(g00, g11), g22);
    for (int k = 0; k < lt.dir_count; ++k) {
        const light_term& t = lt.dir[k];
        const std::int32_t l[3] = {t.l.x.raw(), t.l.y.raw(), t.l.z.raw()}, h[3] = {t.h.x.raw(), t.h.y.raw(), t.h.z.raw()};
        const std::int32_t l0 = dot(n[0], l), l1 = dot(n[1], l), l2 = dot(n[2], l);
        g.lmin[k] = lesser(lesser(l0, l1), l2);
        g.lmax[k] = greater(greater(l0, l1), l2);
        const std::int32_t h0 = dot(n[0], h), h1 = dot(n[1], h), h2 = dot(n[2], h);
        g.hmin[k] = lesser(lesser(h0, h1), h2);
        g.hmax[k] = greater(greater(h0, h1), h2);
    }
    return true;
}

namespace detail {
// An upper bound (q14) of whole_triangle_error's range(X).hi for the vertex maximum x of n_i . X
// (2.28) and its nmin (q14): the smallest 256 b - e (b = 1..64) that is at least it, else 16384 (its
// clamp). With x >= 0, r.hi = trunc((x + nmin - 1) / nmin) + 1 <= K exactly when x + nmin - 1 < K nmin
// (K >= 1): one 32-bit product a step, no division (K nmin <= 16384 * 16386 < 2^29). With x < 0,
// r.hi = trunc(x / 16386) + 1 <= 1.
[[nodiscard]] constexpr std::int32_t whole_range_hi(std::int32_t x, std::int32_t nmin, std::int32_t e) {
    if (x < 0) return 1;
    for (std::int32_t b = (x >> 22) > 1 ? (x >> 22) : 1; b <= 64; ++b) {
        const std::int32_t k = 256 * b - e;
        if (k >= 1 && x + nmin - 1 < k * nmin) return k;
    }
    return 16384;
}

// An upper bound of spec_curvature15(t15, n, true, true) over the table bin t15 in (512 (b - 1), 512 b]
// (b = 0: t15 = 0). Not its value at 512 b: pow_up15's rounding (+ 4) keeps t^(n-2) from falling
// below 4 / 32768 where the exact power is smaller, so the first term n(n-1) t^(n-2) (1 - t^2) falls
// with t there. With P(t) = pow_up15 nondecreasing in t (tested), over the bin it is at most
// n(n-1) P(t_hi) (1 - t_lo^2) where any t of the bin is on the rising side, 2(n-1) where any is past
// it; the second term 37/32 n P(t) is at most its value at t_hi.
// p2 = pow_up15(512 b, n - 2) (0 when n < 2), p1 = pow_up15(512 b, n - 1): the powers the bound takes.
[[nodiscard]] constexpr std::uint64_t spec_curvature_over_bin_of(std::uint32_t b, std::uint32_t n, std::uint64_t p2,
                                                                 std::uint64_t p1) {
    const std::uint64_t nn = n, hi = std::uint64_t(b) * 512u, lo = b == 0 ? 0 : hi - 512u;
    const std::uint64_t limit = (nn - 2 + (n < 2 ? 2 : 0)) * (std::uint64_t(1) << 30);  // t^2 n <= (n-2) 2^30: rising
    std::uint64_t first = 0;
    if (mul_u64(mul_u64(lo, lo), nn) <= limit)
        first = (mul_u64(mul_u64(mul_u64(nn, nn - 1), p2), (std::uint64_t(1) << 30) - mul_u64(lo, lo)) +
                 ((std::uint64_t(1) << 30) - 1)) >> 30;
    if (mul_u64(mul_u64(hi, hi), nn) > limit) {
        const std::uint64_t past = 2 * (nn - 1) * 32768;
        first = past > first ? past : first;
    }
    return first + (mul_u64(37 * nn, p1) + 31) / 32;
}
[[nodiscard]] constexpr std::uint64_t spec_curvature_over_bin(std::uint32_t b, std::uint32_t n) {
    const std::uint64_t hi = std::uint64_t(b) * 512u;
    return spec_curvature_over_bin_of(b, n, n >= 2 ? pow_up15(hi, n - 2) : 0, pow_up15(hi, n - 1));
}
} // namespace detail

// The quick tests of level (a), prepared once per draw (the powers of t the t^n terms come from,
// spec_powers; the lights' channel maxima), then asked once per mesh triangle.
template <int MaxLights>
class whole_tests {
public:
    // lt: directional lights and a viewer at infinity; e: the noise whole_triangle_error is given.
    // The upper test runs only with shininess >= 2 (n = 1 has a kink at N.H = 0) and where its terms
    // at every t = b / 64 fit 32 bits.
    void prepare(const lighting<MaxLights>& lt, bool specular, const eval_noise& e, std::uint32_t budget_q8) {
        budget_ = budget_q8;
        e_ = e;
        spec_ = specular;
        upper_ = e.nl >= 0 && e.nl < 256 && e.nh >= 0 && e.nh < 256;  // whole_range_hi's K >= 1
        lower_limit_ = detail::sat_mul(std::uint64_t(6) * budget_q8, std::uint64_t(1) << 28);
        lower_limit_ += (lower_limit_ >> 12) + 1;  // w^2's 2^-12 (cannot_fit); cannot wrap: <= 2^63
        upper_ = upper_ && (!specular || lt.shininess >= 2);
        powers_.prepare(lt.shininess);
        for (std::uint32_t b = 0; b <= 64 && upper_ && specular; ++b)
            upper_ = nh_noise(b) < (std::uint64_t(1) << 32) && curvature_up(b) < (std::uint64_t(1) << 32);
        for (int k = 0; k < lt.dir_count; ++k) {
            const light_term& t = lt.dir[k];
            std::uint32_t kd = 0, ks = 0, nd = 0;
            for (int c = 0; c < 3; ++c) {
                kd = t.kd[c] > kd ? t.kd[c] : kd;
                ks = t.ks[c] > ks ? t.ks[c] : ks;
                const std::uint64_t d = (detail::mul_u64(t.kd[c], std::uint64_t(e.nl)) + 16383) >> 14;
                nd = d > nd ? std::uint32_t(d) : nd;
            }
            w2d_[k] = std::uint32_t((std::uint64_t(kd) * 37 + 31) / 32);
            ks_[k] = ks;
            nd_[k] = nd;
            upper_ = upper_ && kd < (1u << 17) && ks < (1u << 17);
        }
    }

    // The powers of t at t = b / 64 the tests take their specular terms from (also the shader's
    // lower bound, cannot_pay).
    [[nodiscard]] const spec_powers& powers() const { return powers_; }

    // Level (a) certainly does not fit: W2 w^2 / 6 > budget with W2 and w from below. w^2 >=
    // |n_i - n_j|^2 (1 - 2^-12): |N| <= 1 + 2^-13 and whole_triangle_error's approx_sqrt64 may be
    // 2^-15.19 low, hence the threshold's factor 1 + 2^-12. W2 at least 37/32 kd of each light lit at
    // some vertex plus the specular weight at the largest vertex N.H (spec_curvature15 at t =
    // floor(64 t) / 64, not rounded up: it grows with t), per channel as whole_triangle_error takes them.
    [[nodiscard]] bool cannot_fit(const lighting<MaxLights>& lt, const whole_geometry<MaxLights>& g) const {
        std::uint64_t w2[3] = {0, 0, 0};
        for (int k = 0; k < lt.dir_count; ++k) {
            if (g.lmax[k] <= 0) continue;
            const light_term& t = lt.dir[k];
            const std::int32_t h = g.hmax[k];
            const std::uint32_t bin = h <= 0 ? 0u : (h >= (64 << 22) ? 64u : static_cast<std::uint32_t>(h >> 22));
            const bool with_spec = spec_ && h > 0;
            const std::uint32_t spec_lo = with_spec ? std::uint32_t(powers_.curvature_lo(bin)) : 0u;
            for (int c = 0; c < 3; ++c)
                w2[c] += detail::diffuse_curvature(t.kd[c]) + (with_spec ? detail::mul_shr15(t.ks[c], spec_lo) : 0);
        }
        const std::uint64_t most = w2[0] > w2[1] ? (w2[0] > w2[2] ? w2[0] : w2[2]) : (w2[1] > w2[2] ? w2[1] : w2[2]);
        return detail::sat_mul(most, std::uint64_t(std::uint32_t(g.d2))) > lower_limit_;
    }

    // An upper bound of whole_triangle_error's value (UINT64_MAX where it does not apply: nmin2 < 3/4,
    // a terminator, n = 1, saturation). Each term is at least its counterpart there:
    //  - nmin2 >= 3/4 (x = 1 - nmin2 <= 1/4, so 1/(1 - x) <= 1 + x + 2x^2): q_hi >= d2 * 2^32 / nmin2 >=
    //    whole_triangle_error's q; its w = approx_sqrt64(q) + 1 with approx_sqrt64(q) <= sqrt(q) (1 +
    //    2^-15.19) (rsqrt32's exhaustive bound is 2^-15.40), so w^2 <= q + q / 2^14 + 2^17 + 8 for q < 2^32;
    //  - every light unlit at every vertex (no term there either) or lit with margin (no terminator:
    //    range(L).lo >= noise, exactly when lmin >= (noise + 1) * 16386), so W1 has no terminator;
    //    no n = 1 kink (shininess >= 2); no saturation: each channel's top, with N.L's and t^n's
    //    upper bounds, stays below 255;
    //  - W2 and fixed from channel maxima per light (max_c sum_l >= ... <= sum_l max_c) and t^n terms
    //    at the table entry b = ceil(t15 / 512) >= t15 (the tables' functions are nondecreasing in t).
    [[nodiscard]] std::uint64_t upper_error(const lighting<MaxLights>& lt, const whole_geometry<MaxLights>& g) const {
        terms r;
        return clean(lt, g, r) ? r.curvature + r.fixed : UINT64_MAX;
    }
    // Level (a) certainly fits: the upper bound above, else (when that is within 4x the budget, where
    // the split bound has been seen to recover a triangle) adaptive_split.hpp's bound plus the same
    // fixed term, within the budget.
    [[nodiscard]] bool fits(const lighting<MaxLights>& lt, const whole_geometry<MaxLights>& g) const {
        terms r;
        if (!clean(lt, g, r) || r.fixed > budget_) return false;
        const std::uint64_t fixed_budget = budget_ - r.fixed;
        if (r.curvature <= fixed_budget) return true;
        if (r.fixed >= budget_ || r.curvature > 4 * std::uint64_t(fixed_budget)) return false;
        return split(lt, g, r) <= fixed_budget;
    }
    // The least of the two bounds (8.8 LSB; UINT64_MAX: neither applies), for the tests and the slack
    // measurements: what fits() compares with the budget, without its 4x shortcut.
    [[nodiscard]] std::uint64_t level_error(const lighting<MaxLights>& lt, const whole_geometry<MaxLights>& g) const {
        terms r;
        if (!clean(lt, g, r)) return UINT64_MAX;
        const std::uint64_t s = split(lt, g, r);
        return (s < r.curvature ? s : r.curvature) + r.fixed;
    }

private:
    // No initialisers (a memset per triangle on the Cortex-M0): clean() writes every field it returns
    // true with (lit[k] for k < dir_count), and nothing reads them otherwise.
    struct terms {
        std::uint64_t curvature, fixed;  // W2 w^2 / 6 and the fixed term (8.8), from above
        bool lit[MaxLights];             // lit at every point (else unlit everywhere)
    };
    // The shared part of the upper bounds: false where a terminator may cross, n = 1 has its kink,
    // or a channel may saturate (the kink terms, which neither upper bound carries).
    bool clean(const lighting<MaxLights>& lt, const whole_geometry<MaxLights>& g, terms& r) const {
        if (!upper_ || g.nmin2 < 3 * (1 << 26)) return false;
        const std::uint64_t w2 = w2_upper(g);
        if (w2 >= (std::uint64_t(1) << 32)) return false;
        const std::int32_t nmin = std::int32_t(approx_sqrt64(std::uint64_t(g.nmin2))) - 1;  // as whole_triangle_error
        const std::int32_t lit_margin = (std::int32_t(e_.nl) + 1) * 16386;
        // Lit past the specular gate's ramp too (evaluate.hpp), where the bounds take g = 1.
        const std::int32_t open_margin = spec_ ? (specular_ramp_q14 + std::int32_t(e_.nl) + 1) * 16386 : lit_margin;
        const std::int32_t enh = std::int32_t(e_.nh), enl = std::int32_t(e_.nl);
        std::uint64_t W2 = 0, fixed = 16;
        std::uint32_t top[3];
        for (int c = 0; c < 3; ++c) top[c] = (lt.ambient[c] >> 8) + 1;
        for (int k = 0; k < lt.dir_count; ++k) {
            r.lit[k] = false;
            if (g.lmax[k] <= -lit_margin) continue;      // unlit everywhere: whole_triangle_error adds nothing
            if (g.lmin[k] < open_margin) return false;  // a terminator or the gate may cross: their terms
            r.lit[k] = true;
            const light_term& t = lt.dir[k];
            std::uint32_t b = 0;  // the table entry at or above t15 = 2 (range(H).hi + noise)
            if (spec_) {
                const std::int32_t t15 = 2 * (detail::whole_range_hi(g.hmax[k], nmin, enh) + enh);
                b = t15 >= 32768 ? 64u : std::uint32_t((t15 + 511) >> 9);
            }
            const std::uint32_t nl = std::uint32_t(detail::whole_range_hi(g.lmax[k], nmin, enl) + enl);
            // The specular terms at entry b (0 without specular); each < 2^32 (prepare).
            const std::uint32_t c15 = spec_ ? std::uint32_t(curvature_up(b)) : 0u;
            const std::uint32_t nhn = spec_ ? std::uint32_t(nh_noise(b)) : 0u;
            const std::uint32_t p0 = spec_ ? std::uint32_t(powers_.up(2, b)) : 0u;
            W2 += w2d_[k] + ((detail::mul_u64(ks_[k], c15) + 32767) >> 15);
            fixed += 2 * (nd_[k] + ((detail::mul_u64(ks_[k], nhn) + (1u << 29) - 1) >> 29));
            for (int c = 0; c < 3; ++c) top[c] += ((t.kd[c] * nl) >> 14) + 1 + ((t.ks[c] * p0 + 32767) >> 15);
        }
        for (int c = 0; c < 3; ++c)
            if (top[c] + fixed - 16 >= 255u * 256u) return false;  // may saturate: the kink term
        r.curvature = detail::ceil_div_6_2_32(detail::sat_mul(w2, W2));
        r.fixed = fixed;
        return true;
    }
    std::uint64_t split(const lighting<MaxLights>& lt, const whole_geometry<MaxLights>& g, const terms& r) const {
        return whole_split_error(lt, spec_, g, r.lit);
    }
    // An upper bound of whole_triangle_error's w^2 (w = approx_sqrt64(q) + 1, q = floor(d2 2^32 /
    // nmin2)), 2^-32 rad^2; nmin2 >= 3/4 in 2.28.
    [[nodiscard]] static std::uint64_t w2_upper(const whole_geometry<MaxLights>& g) {
        const std::uint64_t d2 = std::uint32_t(g.d2);
        std::uint64_t q = d2 * 16;
        if (g.nmin2 < (1 << 28)) {
            const std::uint32_t e = std::uint32_t((1 << 28) - g.nmin2);  // x = e / 2^28 <= 1/4
            const std::uint64_t t1 = (detail::mul_u64(d2, e) + (1u << 24) - 1) >> 24;  // 16 d2 x, up
            if (t1 >= (std::uint64_t(1) << 32)) return std::uint64_t(1) << 32;
            q += t1 + ((detail::mul_u64(t1, e) + (1u << 27) - 1) >> 27);  // + 16 d2 x * 2x, up
        }
        return q + (q >> 14) + (1u << 17) + 8;
    }
    // The specular terms at t = b / 64 (b = 0..64), from powers_: spec_curvature_over_bin (up), and
    // n t^(n-1) e.nh + the table's error (the N.H noise term, t^(n-1) rounded up).
    [[nodiscard]] std::uint64_t curvature_up(std::uint32_t b) const {
        return detail::spec_curvature_over_bin_of(b, std::uint32_t(powers_.n), powers_.n >= 2 ? powers_.up(0, b) : 0,
                                                  powers_.up(1, b));
    }
    [[nodiscard]] std::uint64_t nh_noise(std::uint32_t b) const {
        return detail::mul_u64(detail::mul_u64(std::uint64_t(powers_.n), powers_.up(1, b)), std::uint64_t(e_.nh)) +
               (e_.table15 << 14);
    }
    spec_powers powers_{};                 // t^(n-2), t^(n-1), t^n at t = b / 64
    std::uint32_t w2d_[MaxLights]{}, ks_[MaxLights]{}, nd_[MaxLights]{};  // per light: ceil(37/32 kd), ks, noise of N.L (maxima)
    std::uint64_t lower_limit_ = 0;        // 6 * budget * 2^28
    std::uint32_t budget_ = 0;
    eval_noise e_{};
    bool spec_ = false, upper_ = false;
};

} // namespace q3d::shade
