// q3d/shade/adaptive_shader.hpp - the combined kernel with the segment length chosen per triangle
// from an error budget, and exact per-pixel lighting wherever segments would not pay.
//
// adaptive_triangle (the triangle hook) bounds, per light, the range of N.L and N.H over the cone of
// the triangle's vertex normals (widened by how far L, V and H turn over the triangle for point
// lights and a local viewer: radius / distance), and from them the error weights of adaptive.hpp:
// diffuse curvature, the specular curvature at the largest N.H the triangle can reach (so triangles
// far from a highlight get long segments), the terminator's kink and the specular gate's jump. It
// also keeps a lower bound of the distance to the nearest point light or local eye.
// adaptive_shader, per span of n pixels:
//   - n <= 2: the exact per-pixel loop (combined_shader at k = 0 runs phong_shader's loop, no
//     segment set-up; a segment would evaluate both pixels anyway);
//   - else, at the first such span of a triangle (or when the steps change, as for the fan
//     triangles of a clipped polygon), the triangle's weights (computed lazily here, so triangles
//     drawn with short spans only never pay for them), the span's per-pixel steps turned into a turn
//     rate, and L_max = choose_length(rate, w2, w1, budget, k_max) (1 when the gate's jump exceeds the
//     budget), the longest segment the budget allows, any integer;
//   - L_max < 2: the same exact loop (at phong's per-pixel cost: no segment overhead);
//   - n - 1 <= L_max: one segment (exact ends, interpolated inside: 2 evaluations for the span);
//   - else combined_shader with k = floor(log2 L_max) (every segment, the partial one too, <= L_max).
// Per triangle: 64-bit and a few divisions; per span: a length compare and the steps' compare; per
// pixel: phong_shader's or combined_shader's work.
// The budget is LSB of an 8-bit channel with 8 fraction bits (256 = 1 LSB), the user's dial.
#pragma once
#include <cstdint>

#include "q3d/geometry/vertex.hpp"
#include "q3d/shade/adaptive.hpp"
#include "q3d/shade/combined.hpp"

namespace q3d::shade {

struct adaptive_state {
    std::int32_t n[3][3]{};      // vertex normals, q2_14
    std::int32_t p[3][3]{};      // vertex positions, position-varying units (when needed)
    std::uint64_t dist_min = 0;  // position-varying units, to the nearest point light or local eye
    bool points = false;         // whether dist_min applies
    std::uint64_t gain_q8 = 256; // how much faster than L and V the half vectors turn (q8)
    error_weights w{};           // this triangle's error weights (adaptive.hpp)
    bool dirty = true;
};

namespace detail {
// delta = radius / distance as q14 radians (an upper bound of how far a direction towards a point at
// that distance turns over the triangle); 16384 (a radian: no bound) when the point is that close.
[[nodiscard]] inline std::int64_t turn_q14(std::uint64_t radius, std::uint64_t dist) {
    if (dist <= radius + 1) return 16384;
    const std::uint64_t d = (radius * 16384) / (dist - radius);
    return d >= 16384 ? 16384 : std::int64_t(d);
}
[[nodiscard]] constexpr std::uint32_t channel_max(const std::uint32_t c[3]) {
    const std::uint32_t a = c[0] > c[1] ? c[0] : c[1];
    return a > c[2] ? a : c[2];
}
// A unit vector good enough for bounds: shifted into int32 range, then the per-pixel unit_of.
[[nodiscard]] inline vec3_n unit64(std::int64_t x, std::int64_t y, std::int64_t z) {
    while (x >= (std::int64_t(1) << 30) || x <= -(std::int64_t(1) << 30) || y >= (std::int64_t(1) << 30) ||
           y <= -(std::int64_t(1) << 30) || z >= (std::int64_t(1) << 30) || z <= -(std::int64_t(1) << 30)) {
        x /= 2; y /= 2; z /= 2;
    }
    return unit_of(static_cast<std::int32_t>(x), static_cast<std::int32_t>(y), static_cast<std::int32_t>(z));
}
} // namespace detail

// Triangle hook: records the vertex normals (and positions); the weights are computed lazily at the
// triangle's first span, so culled and clipped-away triangles cost only this copy.
template <unsigned Features>
struct adaptive_triangle {
    adaptive_state* state;

    template <int NV>
    bool operator()(std::uint32_t, std::uint32_t, std::uint32_t, const clip_vertex<NV>* v) const {
        for (int j = 0; j < 3; ++j)
            for (int c = 0; c < 3; ++c) state->n[j][c] = v[j].v[c];
        if constexpr (needs_position(Features)) {
            static_assert(NV >= 6, "positions needed");
            for (int j = 0; j < 3; ++j)
                for (int c = 0; c < 3; ++c) state->p[j][c] = v[j].v[3 + c];
        }
        state->dirty = true;
        return true;
    }
};

namespace detail {
// How far H = normalize(L + V) turns when L and V turn by `turn` (q14 rad) in all: |dH| <= |dL + dV| /
// |L + V|, with |L + V| >= |L0 + V0| - turn. Also the gain of H's turn rate over the turn rate of L
// and V (q8): 2 / |L + V|min, doubled for H'' (docs/shading.md). 16384 / UINT32_MAX: no bound.
struct half_turn {
    std::int64_t turn = 0;
    std::uint64_t gain_q8 = 256;
};
[[nodiscard]] inline half_turn half_vector_turn(const vec3_n& l, const vec3_n& v, std::int64_t turn) {
    const std::uint64_t s0 = length3(std::int64_t(l.x.raw()) + v.x.raw(), std::int64_t(l.y.raw()) + v.y.raw(),
                                     std::int64_t(l.z.raw()) + v.z.raw());
    const std::int64_t smin = std::int64_t(s0) - turn - 8;
    if (smin <= 1024) return {16384, 1u << 20};
    return {(turn * 16384 + smin - 1) / smin + 4, (std::uint64_t(4) * 16384 * 256 + std::uint64_t(smin) - 1) / std::uint64_t(smin)};
}
} // namespace detail

// The per-triangle bounds of adaptive.hpp for the triangle recorded in `state`. 64-bit setup.
// Evaluation noise (q14 units of N.L / N.H): u = unit_of(N) is within 3 of the exact unit vector
// (shift rounding 0.87 plus normalize_n's 1 LSB per component, as a vector); a per-point L, V or H
// from unit_of likewise, H's error amplified by 2^14 / |L + V|.
template <unsigned Features, int MaxLights>
inline void triangle_weights(const lighting<MaxLights>& lt, const specular_table& spec, adaptive_state& st) {
    constexpr bool specular = (Features & feature_specular) != 0;
    constexpr bool local_viewer = (Features & feature_local_viewer) != 0;
    const normal_cone cone = make_cone(st.n[0], st.n[1], st.n[2]);
    light_weights w{};
    std::int64_t cen[3] = {0, 0, 0};  // centroid, position-varying units
    std::uint64_t radius = 0;
    vec3_n view = normal_default;
    std::int64_t view_turn = 0;
    std::uint64_t dist_min = UINT64_MAX, gain = 256;
    eval_noise e{};
    if constexpr (specular) e.table15 = table_error15(lt.shininess, spec.bits());
    (void)spec;
    if constexpr (needs_position(Features)) {
        for (int c = 0; c < 3; ++c) cen[c] = (std::int64_t(st.p[0][c]) + st.p[1][c] + st.p[2][c]) / 3;
        for (int j = 0; j < 3; ++j) {
            const std::uint64_t d = length3(st.p[j][0] - cen[0], st.p[j][1] - cen[1], st.p[j][2] - cen[2]);
            radius = d > radius ? d : radius;
        }
        radius += 2;  // the centroid's truncation
        if constexpr (local_viewer) {
            const std::uint64_t d = length3(cen[0], cen[1], cen[2]);
            dist_min = d > radius ? d - radius : 0;
            view = detail::unit64(-cen[0], -cen[1], -cen[2]);
            view_turn = detail::turn_q14(radius, d) + 4;
        }
    }
    for (int i = 0; i < lt.dir_count; ++i) {
        const light_term& t = lt.dir[i];
        vec3_n h = t.h;
        std::int64_t hturn = 0;
        eval_noise el = e;
        if constexpr (local_viewer) {
            h = detail::unit64(std::int64_t(t.l.x.raw()) + view.x.raw(), std::int64_t(t.l.y.raw()) + view.y.raw(),
                               std::int64_t(t.l.z.raw()) + view.z.raw());
            const detail::half_turn ht = detail::half_vector_turn(t.l, view, view_turn);
            hturn = ht.turn + 4;
            if (specular) gain = ht.gain_q8 > gain ? ht.gain_q8 : gain;
            el.nh = 3 + 3 + (ht.turn >= 16384 ? 16384 : (3 * std::int64_t(ht.gain_q8)) / 256 + 1);
        }
        add_light_weights(w, dot_over_cone(cone, t.l, 0), dot_over_cone(cone, h, hturn), t.kd, t.ks, lt.shininess,
                          specular, el);
    }
    if constexpr ((Features & feature_point_lights) != 0) {
        for (int i = 0; i < lt.point_count; ++i) {
            const light_term& t = lt.point[i];
            // Light position in varying units (kernel units >> 8).
            const std::int64_t d[3] = {(t.p[0] >> 8) - cen[0], (t.p[1] >> 8) - cen[1], (t.p[2] >> 8) - cen[2]};
            const std::uint64_t dist = length3(d[0], d[1], d[2]);
            const std::uint64_t lo = dist > radius ? dist - radius : 0;
            dist_min = lo < dist_min ? lo : dist_min;
            const vec3_n l = detail::unit64(d[0], d[1], d[2]);
            const std::int64_t lturn = detail::turn_q14(radius, dist) + 4;
            const vec3_n h = detail::unit64(std::int64_t(l.x.raw()) + view.x.raw(), std::int64_t(l.y.raw()) + view.y.raw(),
                                            std::int64_t(l.z.raw()) + view.z.raw());
            const detail::half_turn ht = detail::half_vector_turn(l, view, lturn + view_turn);
            if (specular) gain = ht.gain_q8 > gain ? ht.gain_q8 : gain;
            eval_noise el = e;
            el.nl = 3 + 3;
            el.nh = 3 + 3 + (ht.turn >= 16384 ? 16384 : (6 * std::int64_t(ht.gain_q8)) / 256 + 1);
            add_light_weights(w, dot_over_cone(cone, l, lturn), dot_over_cone(cone, h, ht.turn + 4), t.kd, t.ks,
                              lt.shininess, specular, el);
        }
    }
    st.points = dist_min != UINT64_MAX;
    st.dist_min = st.points ? dist_min : 0;
    st.gain_q8 = gain;
    st.w = finish_weights(w, lt.ambient);
}

template <class Target, class Depth, unsigned Features, int MaxLights = default_max_lights>
class adaptive_shader {
public:
    using kernel = combined_shader<Target, Depth, Features, MaxLights>;
    // budget_q8: LSB << 8; k_max: the longest segments allowed (0..max_segment_k).
    adaptive_shader(Target& t, Depth* d, const lighting<MaxLights>& lt, const specular_table& spec,
                    adaptive_state& st, std::uint32_t budget_q8, int k_max = 6)
        : kernel_(t, d, lt, spec, 0), lt_(&lt), spec_(&spec), state_(&st), budget_(budget_q8),
          k_max_(k_max < 0 ? 0 : (k_max > max_segment_k ? max_segment_k : k_max)) {
        // The specular curvature weight of add_light_weights at t = i / 64 (1.15; it grows with t, so
        // entry floor(64 t) bounds it from below at t). Per draw: 65 pairs of pow_unit_int.
        const std::uint32_t n = static_cast<std::uint32_t>(lt.shininess);
        for (std::uint32_t i = 0; i <= 64; ++i) {
            const std::uint64_t t15 = i * 512u;
            const std::uint64_t p2 = n >= 2 ? pow_unit_int(std::uint32_t(t15), n - 2) : 0;
            const std::uint64_t p1 = pow_unit_int(std::uint32_t(t15), n - 1);
            const std::uint64_t c15 = std::uint64_t(n) * (n - 1) * p2 + 2u * n * p1;
            spec_curvature_lo_[i] = static_cast<std::uint32_t>(c15 < 4u * n * 32768u ? c15 : 4u * n * 32768u);
        }
    }

    template <int NV>
    void operator()(const span<NV>& s) {
        const int n = s.x1 - s.x0;
        if (n <= 2) {  // both pixels would be segment ends: the exact path, without segment set-up
            kernel_.set_k(0);
            kernel_(s);
            return;
        }
        if (state_->dirty && cannot_pay(s)) {  // a new triangle whose bound is sure to give L_max < 2
            for (int i = 0; i < NV && i < 8; ++i) last_dv_[i] = s.dv[i];
            set_length(1);
            state_->dirty = false;
        }
        if (state_->dirty) triangle_weights<Features>(*lt_, *spec_, *state_);
        bool same = !state_->dirty;
        for (int i = 0; i < NV && same; ++i) same = s.dv[i] == last_dv_[i];
        if (!same) {
            for (int i = 0; i < NV && i < 8; ++i) last_dv_[i] = s.dv[i];
            set_length(pick_length(s));
            state_->dirty = false;
        }
        // L_max < 2: k = 0, combined_shader's exact (phong) loop; else one segment or 2^k ones.
        kernel_.set_k(length_ < 2 ? 0 : (static_cast<std::uint32_t>(n - 1) <= length_ ? max_segment_k : k_));
        kernel_(s);
    }
    // The k of the triangle's power-of-two segments (floor(log2 L_max)); 0: exact lighting.
    [[nodiscard]] int k() const { return k_; }
    // The longest segment the budget allows on the current triangle, pixels (1: exact lighting).
    [[nodiscard]] std::uint32_t segment_length() const { return length_; }

private:
    void set_length(std::uint32_t len) {
        length_ = len;
        k_ = 0;
        while (k_ < max_segment_k && (2u << k_) <= len) ++k_;
    }
    // A cheap lower bound of what triangle_weights and pick_length would compute (~30 operations a
    // light): the turn rate is at least |dN/dx| (|N| <= 1 over the triangle); w2 at least 13/8 * kd
    // of every light lit at some vertex (N.L has the sign of a linear function for directional
    // lights, and the cone bound's range holds the vertex values for point lights), plus the
    // specular weight at the largest vertex N.H (per-draw table, entry floor(64 t): the weight grows
    // with t); w1 at least kd of every light whose N.L changes sign between vertices (a terminator).
    // When even that fails a 2-pixel segment, the full bound (~2-3k operations) would too: the
    // triangle goes the exact way without computing it. The exact path is always within budget, so
    // this shortcut can only cost speed, never accuracy.
    template <int NV>
    bool cannot_pay(const span<NV>& s) const {
        constexpr bool spec_lo = (Features & feature_specular) != 0 && (Features & feature_local_viewer) == 0;
        std::uint64_t w2lo[3] = {0, 0, 0}, w1lo[3] = {0, 0, 0};  // 8.8 LSB, per channel
        for (int i = 0; i < lt_->dir_count; ++i) {
            const light_term& t = lt_->dir[i];
            std::int32_t lo = INT32_MAX, hi = INT32_MIN, h = INT32_MIN;  // vertex N.L range, max N.H (2.28)
            for (int j = 0; j < 3; ++j) {
                const std::int32_t* n = state_->n[j];
                const std::int32_t d = t.l.x.raw() * n[0] + t.l.y.raw() * n[1] + t.l.z.raw() * n[2];
                lo = d < lo ? d : lo;
                hi = d > hi ? d : hi;
                if constexpr (spec_lo) {
                    const std::int32_t e = t.h.x.raw() * n[0] + t.h.y.raw() * n[1] + t.h.z.raw() * n[2];
                    h = e > h ? e : h;
                }
            }
            if (hi <= 0) continue;  // unlit at every vertex: unlit everywhere
            for (int c = 0; c < 3; ++c) w2lo[c] += (std::uint64_t(t.kd[c]) * 13) / 8;
            if (lo < 0)  // the terminator crosses: a kink
                for (int c = 0; c < 3; ++c) w1lo[c] += t.kd[c];
            if constexpr (spec_lo) {
                const std::uint32_t bin = h <= 0 ? 0u : (h >= (64 << 22) ? 64u : static_cast<std::uint32_t>(h >> 22));
                if (h > 0)
                    for (int c = 0; c < 3; ++c) w2lo[c] += (std::uint64_t(t.ks[c]) * spec_curvature_lo_[bin]) >> 15;
            }
        }
        if constexpr ((Features & feature_point_lights) != 0) {
            // The sign of N.L at each vertex, exact: n_j . (P_light - p_j), positions in varying units.
            for (int i = 0; i < lt_->point_count; ++i) {
                const light_term& t = lt_->point[i];
                bool lit = false, dark = false;
                for (int j = 0; j < 3; ++j) {
                    const std::int32_t* n = state_->n[j];
                    const std::int32_t* q = state_->p[j];
                    const std::int64_t d = std::int64_t(n[0]) * ((t.p[0] >> 8) - q[0]) +
                                           std::int64_t(n[1]) * ((t.p[1] >> 8) - q[1]) +
                                           std::int64_t(n[2]) * ((t.p[2] >> 8) - q[2]);
                    lit = lit || d > 0;
                    dark = dark || d < 0;
                }
                if (!lit) continue;
                for (int c = 0; c < 3; ++c) w2lo[c] += (std::uint64_t(t.kd[c]) * 13) / 8;
                if (dark)
                    for (int c = 0; c < 3; ++c) w1lo[c] += t.kd[c];
            }
        }
        // w >= |D| (2^-30 units per component, |N| <= 1): back to the 2^-16 rad units of segment_fits.
        const std::uint64_t d2 = std::uint64_t(std::int64_t(s.dv[0]) * s.dv[0]) +
                                 std::uint64_t(std::int64_t(s.dv[1]) * s.dv[1]) +
                                 std::uint64_t(std::int64_t(s.dv[2]) * s.dv[2]);
        const std::uint64_t w = approx_sqrt64(d2) >> 14;
        if (w >= (1u << 16)) return true;
        auto most = [](const std::uint64_t* a) { return a[0] > a[1] ? (a[0] > a[2] ? a[0] : a[2]) : (a[1] > a[2] ? a[1] : a[2]); };
        return !segment_fits(2, static_cast<std::uint32_t>(w), most(w2lo), most(w1lo), budget_);
    }
    template <int NV>
    std::uint32_t pick_length(const span<NV>& s) const {
        const std::int32_t dn[3] = {s.dv[0], s.dv[1], s.dv[2]};
        std::uint64_t w = normal_turn_rate(dn, state_->n[0], state_->n[1], state_->n[2]);
        if constexpr (needs_position(Features)) {
            if (state_->points) {
                const std::int32_t dp[3] = {s.dv[3], s.dv[4], s.dv[5]};
                w += (std::uint64_t(point_turn_rate(dp, state_->dist_min)) * state_->gain_q8 + 255) >> 8;
            }
        }
        const error_weights& lw = state_->w;
        if (lw.fixed >= budget_) return 1;  // the gate's jump and the noise alone use the budget up
        return choose_length(w >= (1u << 16) ? (1u << 16) : static_cast<std::uint32_t>(w), lw.w2, lw.w1,
                             budget_ - static_cast<std::uint32_t>(lw.fixed), k_max_);
    }
    kernel kernel_;
    const lighting<MaxLights>* lt_;
    const specular_table* spec_;
    adaptive_state* state_;
    std::uint32_t budget_;
    int k_max_;
    std::uint32_t length_ = 1;
    int k_ = 0;
    std::int32_t last_dv_[8]{};
    std::uint32_t spec_curvature_lo_[65]{};  // 1.15, <= 4 * 1024 * 2^15
};

} // namespace q3d::shade
