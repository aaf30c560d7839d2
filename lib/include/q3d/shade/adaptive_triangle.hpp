// q3d/shade/adaptive_triangle.hpp - the per-triangle error bound of the adaptive kernel for segments
// along spans (levels (b) and (c) of adaptive_shader.hpp).
//
// triangle_weights() bounds, per light, the range of N.L and N.H over the cone of the triangle's
// vertex normals (widened by how far L, V and H turn over the triangle for point lights and a local
// viewer: radius / distance, H's turn amplified by 1 / |L + V|), and from them the error weights of
// adaptive.hpp: diffuse curvature, the specular curvature at the largest N.H the triangle can reach
// (so triangles far from a highlight get long segments), the kinks (terminator, n = 1, saturation),
// the specular gate's jump and the evaluation noise. It also keeps a lower bound of the distance to
// the nearest point light or local eye, for the turn rate of L and V along a span.
// 64-bit and a few divisions: per-triangle setup, never per pixel (~2-3k operations a light).
#pragma once
#include <cstdint>

#include "q3d/shade/adaptive.hpp"
#include "q3d/shade/evaluate.hpp"
#include "q3d/shade/specular.hpp"

namespace q3d::shade {

// The vertex normals (q2_14) and positions (position-varying units, with point lights or a local
// viewer) of the triangle being drawn.
struct triangle_record {
    std::int32_t n[3][3]{};
    std::int32_t p[3][3]{};
};

// What triangle_weights finds.
struct triangle_bound {
    std::uint64_t dist_min = 0;   // position-varying units, to the nearest point light or local eye
    bool points = false;          // whether dist_min applies
    std::uint64_t gain_q8 = 256;  // how much faster than L and V the half vectors turn (q8)
    std::int64_t nmin = 0;        // a lower bound of |N| over the triangle (normal_cone::nmin), q14
    error_weights w{};            // the error weights (adaptive.hpp)
};

namespace detail {
// delta = radius / distance as q14 radians (an upper bound of how far a direction towards a point at
// that distance turns over the triangle); 16384 (a radian: no bound) when the point is that close.
[[nodiscard]] inline std::int64_t turn_q14(std::uint64_t radius, std::uint64_t dist) {
    if (dist <= radius + 1) return 16384;
    const std::uint64_t d = div_u64(radius * 16384, dist - radius);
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

// Where a triangle lies, for point lights and a local viewer: the centroid of its vertex positions
// (position-varying units, truncated), the radius about it that holds them (+2 for the truncation),
// and with a local viewer (the eye at the origin) the centroid's distance, the unit vector towards the
// eye and how far that turns over the triangle (q14 rad, turn_q14 + 4). 64-bit setup.
struct triangle_place {
    std::int64_t cen[3] = {0, 0, 0};
    std::uint64_t radius = 0;
    std::uint64_t eye_dist = 0;
    vec3_n view = normal_default;
    std::int64_t view_turn = 0;
};

template <bool LocalViewer>
[[nodiscard]] inline triangle_place place_of(const triangle_record& st) {
    triangle_place r;
    for (int c = 0; c < 3; ++c) r.cen[c] = (std::int64_t(st.p[0][c]) + st.p[1][c] + st.p[2][c]) / 3;
    for (int j = 0; j < 3; ++j) {
        const std::uint64_t d = length3(st.p[j][0] - r.cen[0], st.p[j][1] - r.cen[1], st.p[j][2] - r.cen[2]);
        r.radius = d > r.radius ? d : r.radius;
    }
    r.radius += 2;  // the centroid's truncation
    if constexpr (LocalViewer) {
        r.eye_dist = length3(r.cen[0], r.cen[1], r.cen[2]);
        r.view = detail::unit64(-r.cen[0], -r.cen[1], -r.cen[2]);
        r.view_turn = detail::turn_q14(r.radius, r.eye_dist) + 4;
    }
    return r;
}

// The per-triangle bounds of adaptive.hpp for the triangle recorded in `state`. 64-bit setup.
// Evaluation noise (q14 units of N.L / N.H): u = unit_of(N) is within 3 of the exact unit vector
// (shift rounding 0.87 plus normalize_n's 1 LSB per component, as a vector); a per-point L, V or H
// from unit_of likewise, H's error amplified by 2^14 / |L + V|.
template <unsigned Features, int MaxLights>
[[nodiscard]] inline triangle_bound triangle_weights(const lighting<MaxLights>& lt, const specular_table& spec,
                                                     const triangle_record& st) {
    constexpr bool specular = (Features & feature_specular) != 0;
    constexpr bool local_viewer = (Features & feature_local_viewer) != 0;
    const normal_cone cone = make_cone(st.n[0], st.n[1], st.n[2]);
    light_weights w{};
    triangle_place pl;
    std::uint64_t dist_min = UINT64_MAX, gain = 256;
    eval_noise e{};
    if constexpr (specular) e.table15 = table_error15(lt.shininess, spec.bits());
    (void)spec;
    if constexpr (needs_position(Features)) {
        pl = place_of<local_viewer>(st);
        if constexpr (local_viewer) dist_min = pl.eye_dist > pl.radius ? pl.eye_dist - pl.radius : 0;
    }
    const std::int64_t* cen = pl.cen;
    const std::uint64_t radius = pl.radius;
    const vec3_n view = pl.view;
    const std::int64_t view_turn = pl.view_turn;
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
                          specular, el, !local_viewer);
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
                              lt.shininess, specular, el, false);
        }
    }
    triangle_bound b{};
    b.points = dist_min != UINT64_MAX;
    b.dist_min = b.points ? dist_min : 0;
    b.gain_q8 = gain;
    b.nmin = cone.mlen == 0 ? 0 : cone.nmin;
    b.w = finish_weights(w, lt.ambient);
    return b;
}

} // namespace q3d::shade
