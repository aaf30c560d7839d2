// q3d/shade/adaptive_shader.hpp - the combined kernel with k chosen per triangle from an error budget.
//
// adaptive_triangle (the triangle hook) bounds, per light, the range of N.L and N.H over the cone of
// the triangle's vertex normals (widened by how far L, V and H turn over the triangle for point
// lights and a local viewer: radius / distance), and from them the error weights of adaptive.hpp:
// diffuse curvature, the specular curvature at the largest N.H the triangle can reach (so triangles
// far from a highlight get long segments), the terminator's kink and the specular gate's jump. It
// also keeps a lower bound of the distance to the nearest point light or local eye. adaptive_shader,
// at the first span of each triangle (or when the steps change, as for the fan triangles of a
// clipped polygon), turns the span's per-pixel steps into a turn rate and picks
// k = choose_k(rate, w2, w1, budget, k_max), or 0 when the gate's jump exceeds the budget. Per triangle: 64-bit and a few divisions; per span: a compare
// of the steps; per pixel: combined_shader's work.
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
    light_weights w{};           // this triangle's error weights (adaptive.hpp)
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

// The per-triangle bounds of adaptive.hpp for the triangle recorded in `state`. 64-bit setup.
template <unsigned Features, int MaxLights>
inline void triangle_weights(const lighting<MaxLights>& lt, adaptive_state& st) {
    constexpr bool specular = (Features & feature_specular) != 0;
    constexpr bool local_viewer = (Features & feature_local_viewer) != 0;
    const normal_cone cone = make_cone(st.n[0], st.n[1], st.n[2]);
    light_weights w{};
    std::int64_t cen[3] = {0, 0, 0};  // centroid, position-varying units
    std::uint64_t radius = 0;
    vec3_n view = normal_default;
    std::int64_t view_turn = 0;
    std::uint64_t dist_min = UINT64_MAX;
    if constexpr (needs_position(Features)) {
        for (int c = 0; c < 3; ++c) cen[c] = (std::int64_t(st.p[0][c]) + st.p[1][c] + st.p[2][c]) / 3;
        for (int j = 0; j < 3; ++j) {
            const std::uint64_t d = length3(st.p[j][0] - cen[0], st.p[j][1] - cen[1], st.p[j][2] - cen[2]);
            radius = d > radius ? d : radius;
        }
        if constexpr (local_viewer) {
            const std::uint64_t d = length3(cen[0], cen[1], cen[2]);
            dist_min = d > radius ? d - radius : 0;
            view = detail::unit64(-cen[0], -cen[1], -cen[2]);
            view_turn = detail::turn_q14(radius, d);
        }
    }
    for (int i = 0; i < lt.dir_count; ++i) {
        const light_term& t = lt.dir[i];
        vec3_n h = t.h;
        if constexpr (local_viewer)
            h = detail::unit64(std::int64_t(t.l.x.raw()) + view.x.raw(), std::int64_t(t.l.y.raw()) + view.y.raw(),
                               std::int64_t(t.l.z.raw()) + view.z.raw());
        add_light_weights(w, dot_over_cone(cone, t.l, 0), dot_over_cone(cone, h, view_turn), detail::channel_max(t.kd),
                          detail::channel_max(t.ks), lt.shininess, specular);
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
            const std::int64_t lturn = detail::turn_q14(radius, dist);
            const vec3_n h = detail::unit64(std::int64_t(l.x.raw()) + view.x.raw(), std::int64_t(l.y.raw()) + view.y.raw(),
                                            std::int64_t(l.z.raw()) + view.z.raw());
            add_light_weights(w, dot_over_cone(cone, l, lturn), dot_over_cone(cone, h, lturn + view_turn),
                              detail::channel_max(t.kd), detail::channel_max(t.ks), lt.shininess, specular);
        }
    }
    st.points = dist_min != UINT64_MAX;
    st.dist_min = st.points ? dist_min : 0;
    st.w = w;
}

template <class Target, class Depth, unsigned Features, int MaxLights = default_max_lights>
class adaptive_shader {
public:
    using kernel = combined_shader<Target, Depth, Features, MaxLights>;
    // budget_q8: LSB << 8; k_max: the longest segments allowed (0..max_segment_k).
    adaptive_shader(Target& t, Depth* d, const lighting<MaxLights>& lt, const specular_table& spec,
                    adaptive_state& st, std::uint32_t budget_q8, int k_max = 6)
        : kernel_(t, d, lt, spec, 0), lt_(&lt), state_(&st), budget_(budget_q8),
          k_max_(k_max < 0 ? 0 : (k_max > max_segment_k ? max_segment_k : k_max)) {}

    template <int NV>
    void operator()(const span<NV>& s) {
        if (state_->dirty) triangle_weights<Features>(*lt_, *state_);
        bool same = !state_->dirty;
        for (int i = 0; i < NV && same; ++i) same = s.dv[i] == last_dv_[i];
        if (!same) {
            for (int i = 0; i < NV && i < 8; ++i) last_dv_[i] = s.dv[i];
            kernel_.set_k(pick_k(s));
            state_->dirty = false;
        }
        kernel_(s);
    }
    [[nodiscard]] int k() const { return kernel_.k(); }

private:
    template <int NV>
    int pick_k(const span<NV>& s) const {
        const std::int32_t dn[3] = {s.dv[0], s.dv[1], s.dv[2]};
        std::uint64_t w = normal_turn_rate(dn, state_->n[0], state_->n[1], state_->n[2]);
        if constexpr (needs_position(Features)) {
            if (state_->points) {
                const std::int32_t dp[3] = {s.dv[3], s.dv[4], s.dv[5]};
                w += point_turn_rate(dp, state_->dist_min);
            }
        }
        const light_weights& lw = state_->w;
        if (lw.jump > budget_) return 0;
        return choose_k(w >= (1u << 16) ? (1u << 16) : static_cast<std::uint32_t>(w), lw.w2, lw.w1, budget_, k_max_);
    }
    kernel kernel_;
    const lighting<MaxLights>* lt_;
    adaptive_state* state_;
    std::uint32_t budget_;
    int k_max_;
    std::int32_t last_dv_[8]{};
};

} // namespace q3d::shade
