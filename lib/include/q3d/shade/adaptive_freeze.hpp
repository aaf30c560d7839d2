// q3d/shade/adaptive_freeze.hpp - a cheaper evaluation for the adaptive kernel with point lights or a
// local viewer: one L and one H per triangle, where the budget allows.
//
// With point lights or a local viewer the exact evaluation normalises L = P_light - P, V = -P and
// H = L + V at every evaluated point: two or three normalisations on top of the normal's, most of
// its cost. Over a small triangle far from the light those vectors barely turn. freeze_lights()
// takes each once, at the triangle's centroid (L_c, V_c, H_c = unit(L_c + V_c)), which lights the
// triangle as directional lights with a viewer at infinity do: the fast per-pixel path of
// evaluate.hpp (light_sum_px), no position varyings, and the directional segment bound.
//
// The error of a frozen evaluation against the exact one at the same pixel (both with the same unit
// normal u, for the normal is normalised alike), per channel, 8.8 LSB, rounded up:
//   sum over lights of  kd * dNL  +  ks * (n t^(n-1) dNH + 2 e_table)  +  [N.L near 0: ks t^n]
// since max(0, .), min(32768, .) and the final saturation are 1-Lipschitz, t^n has slope at most
// n t^(n-1) below the largest reachable t, the two table lookups err by e_table each, and where
// either N.L may be <= 0 the specular gate can be open on one side only. Here
//   dNL = the angle between L(P) and L_c, at most radius / (distance - radius) (detail::turn_q14),
//         plus both unit vectors' rounding (unit_of: 3 q14 units each) and 1 for the dot's;
//         0 for a directional light (its L is the same on both sides);
//   dNH = H's turn (detail::half_vector_turn, from L's and V's) plus both H's rounding, each
//         amplified by 2^14 / |L + V| (3 + 3 * gain / 256 + 1), plus 1;
//   t   = the largest N.H over the normal cone widened by H's turn (dot_over_cone), + dNH + 3;
//   N.L near 0 where the widened cone's smallest N.L is below dNL + 3 (u's rounding); never for a
//   directional light, whose N.L is the same on both sides.
// error = the largest channel's sum + 4 (8.8; the 8.16 truncations of the two sums). The adaptive
// kernel freezes a triangle only when error <= budget, and bounds its segments by the directional
// bound of the frozen lights with budget - error: interpolating frozen ends errs by at most that
// bound against the frozen evaluation, which is within `error` of the exact one.
// Not frozen (error = UINT64_MAX): more lights than MaxLights in all, a vertex position of 2^21
// varying units or more (where the exact path halves its vectors: evaluate.hpp), a normal cone
// that may reach zero, or a light closer than the triangle's radius.
// Two quick tests come first and refuse what the error would: turns_too_much (a lower bound of a
// lit point light's diffuse part, from the longest edge and one distance) and the diffuse part of
// the lights that light a vertex (point_of); only then the cone, H and the dot ranges.
// 64-bit setup, once per tried triangle: about what triangle_weights costs for the same lights.
#pragma once
#include <cstdint>

#include "q3d/shade/adaptive_triangle.hpp"

namespace q3d::shade {

inline constexpr unsigned frozen_features_of(unsigned features) {
    return features & ~(feature_point_lights | feature_local_viewer);
}

// The frozen lighting of the current triangle: every light as a directional one (dir[0..dir_count):
// the directional lights, then the point lights; kd, ks and the ambient as given), and its error.
template <int MaxLights>
struct frozen_lights {
    lighting<MaxLights> lt{};
    std::uint64_t error = UINT64_MAX;  // 8.8 LSB; UINT64_MAX: this triangle is not frozen
    bool possible = false;             // the lights fit MaxLights directional slots
};

// The parts of lt that do not depend on the triangle, laid out once per draw.
template <int MaxLights>
[[nodiscard]] inline frozen_lights<MaxLights> frozen_base(const lighting<MaxLights>& lt) {
    frozen_lights<MaxLights> f;
    f.possible = lt.dir_count + lt.point_count <= MaxLights;
    if (!f.possible) return f;
    for (int c = 0; c < 3; ++c) f.lt.ambient[c] = lt.ambient[c];
    f.lt.shininess = lt.shininess;
    f.lt.position_frac_bits = lt.position_frac_bits;
    f.lt.features = frozen_features_of(lt.features);
    f.lt.kd_max_sum = lt.kd_max_sum;
    f.lt.ks_max_sum = lt.ks_max_sum;
    auto copy = [&](const light_term& t) {
        light_term& d = f.lt.dir[f.lt.dir_count++];
        d.l = t.l;
        d.h = t.h;
        for (int c = 0; c < 3; ++c) {
            d.kd[c] = t.kd[c];
            d.ks[c] = t.ks[c];
        }
    };
    for (int i = 0; i < lt.dir_count; ++i) copy(lt.dir[i]);
    for (int i = 0; i < lt.point_count; ++i) copy(lt.point[i]);
    return f;
}

namespace detail {
// One frozen light's error, added per channel (8.8 LSB): the formula of the header, nl the range of
// N.L over the widened cone, h_hi the largest N.H (q14), dnl and dnh as there.
inline void add_freeze_error(std::uint64_t err[3], dot_range nl, std::int64_t h_hi, const light_term& t,
                             int n, bool specular, std::int64_t dnl, std::int64_t dnh, std::uint64_t table15) {
    if (dnl == 0 && dnh == 0) return;  // the same vectors on both sides: the same terms
    if (nl.hi + dnl + 3 <= 0) return;  // unlit on both sides everywhere (+3: u's rounding)
    // N.L may be below the gate's 1/16 on one side (evaluate.hpp: g differs between the two sides)
    const bool gate = dnl != 0 && nl.lo < specular_ramp_q14 + dnl + 3;
    std::uint64_t nnp1 = 0, p0 = 0;  // n t^(n-1), t^n at the largest t (1.15)
    if (specular && h_hi > -dnh) {
        const std::uint64_t t15 = h_hi + dnh > 0 ? std::uint64_t(h_hi + dnh) * 2 : 0;
        nnp1 = mul_u64(std::uint64_t(n), pow_up15(t15, std::uint32_t(n - 1)));
        p0 = pow_up15(t15, std::uint32_t(n));
    }
    const std::uint64_t nh_part = nnp1 == 0 && p0 == 0 ? 0 : mul_u64(nnp1, std::uint64_t(dnh)) + (2 * table15 << 14);
    for (int c = 0; c < 3; ++c) {
        err[c] += (mul_u64(t.kd[c], std::uint64_t(dnl)) + 16383) >> 14;
        if (!specular) continue;
        err[c] += (mul_u64(t.ks[c], nh_part) + (1ull << 29) - 1) >> 29;
        if (gate) err[c] += (mul_u64(t.ks[c], p0) + 32767) >> 15;
    }
}
// Whether every vertex position component lies below 2^21 varying units (evaluate.hpp's halving
// starts at 2^22).
[[nodiscard]] inline bool positions_small(const triangle_record& st) {
    std::uint32_t m = 0;
    for (int j = 0; j < 3; ++j) m |= max_bits3(st.p[j]);
    return m < (1u << 21);
}

// Whether point light t lights a vertex of the triangle: n_j . (P_light - p_j) > 0, exact. Then it
// lights the triangle somewhere, so its kd * dNL is part of the error.
[[nodiscard]] inline bool lights_a_vertex(const light_term& t, const triangle_record& st) {
    for (int j = 0; j < 3; ++j) {
        const std::int64_t q[3] = {(t.p[0] >> 8) - st.p[j][0], (t.p[1] >> 8) - st.p[j][1], (t.p[2] >> 8) - st.p[j][2]};
        if (dot3(st.n[j], q) > 0) return true;
    }
    return false;
}

// A point light as seen from a triangle: the vector to it from the centroid, its distance, how far
// its direction turns over the triangle (q14, turn_q14 + 4), dNL, and whether it lights a vertex.
struct point_view {
    std::int64_t d[3] = {0, 0, 0};
    std::int64_t lturn = 0, dnl = 0;
    bool lit = false;
};
[[nodiscard]] inline bool point_of(const light_term& t, const triangle_place& pl, point_view& r) {
    for (int c = 0; c < 3; ++c) r.d[c] = (t.p[c] >> 8) - pl.cen[c];
    const std::uint64_t dist = length3(r.d[0], r.d[1], r.d[2]);
    if (dist <= pl.radius + 1) return false;
    r.lturn = turn_q14(pl.radius, dist) + 4;
    r.dnl = r.lturn + 3 + 3 + 1;
    return true;
}

// A quick test that a point light turns too much over the triangle for its diffuse error to fit
// `budget` (8.8 LSB): the radius is at least half the longest edge e, the distance at most |P_light -
// p_0| + the radius, so the turn is at least r / (D + r) for r = e / 2 and D = that distance. A
// speed shortcut only, for a light that lights a vertex (lights_a_vertex: then the full error holds
// kd * dNL; else it may hold no diffuse term for it).
[[nodiscard]] inline bool turns_too_much(const light_term& t, const triangle_record& st, std::uint32_t budget) {
    std::uint64_t e2 = 0;
    for (int j = 0; j < 3; ++j) {
        const std::int32_t* a = st.p[j];
        const std::int32_t* b = st.p[(j + 1) % 3];
        const std::uint64_t d2 = length3_squared(std::int64_t(a[0]) - b[0], std::int64_t(a[1]) - b[1], std::int64_t(a[2]) - b[2]);
        e2 = d2 > e2 ? d2 : e2;
    }
    const std::uint64_t r = approx_sqrt64(e2) / 2;
    const std::uint64_t d = length3((t.p[0] >> 8) - st.p[0][0], (t.p[1] >> 8) - st.p[0][1], (t.p[2] >> 8) - st.p[0][2]);
    const std::uint64_t kd = channel_max(t.kd);  // 8.8
    // kd * (16384 r / (d + r) + 7) / 16384 > budget, multiplied out: positions_small and |P_light| <=
    // 2^30 keep r < 2^22 and d < 2^24, so both products stay below 2^56.
    return mul_u64(kd, 16384 * r + 7 * (d + r)) > mul_u64(std::uint64_t(budget) * 16384, d + r);
}
} // namespace detail

// Freezes the lights of triangle `st` into f (frozen_base's layout): L_c, H_c per light and the
// error of the header. f.error stays UINT64_MAX where the triangle cannot be frozen, and where the
// diffuse part of the error alone (the lights that light a vertex) exceeds `budget` (8.8 LSB): then
// the rest is not computed (the decision is the same; the cone and H cost the most).
template <unsigned Features, int MaxLights>
inline void freeze_lights(const lighting<MaxLights>& lt, const specular_table& spec, const triangle_record& st,
                          std::uint32_t budget, frozen_lights<MaxLights>& f) {
    constexpr bool specular = (Features & feature_specular) != 0;
    constexpr bool local_viewer = (Features & feature_local_viewer) != 0;
    constexpr bool points = (Features & feature_point_lights) != 0;
    f.error = UINT64_MAX;
    if (!f.possible || !detail::positions_small(st)) return;
    detail::point_view pv[points ? MaxLights : 1];
    if constexpr (points)
        for (int i = 0; i < lt.point_count; ++i) {
            pv[i].lit = detail::lights_a_vertex(lt.point[i], st);
            if (pv[i].lit && detail::turns_too_much(lt.point[i], st, budget)) return;
        }
    const triangle_place pl = place_of<local_viewer>(st);
    if (local_viewer && pl.eye_dist <= pl.radius + 1) return;
    if constexpr (points) {
        std::uint64_t lo[3] = {0, 0, 0};  // the diffuse part of the error: a lower bound of the whole
        for (int i = 0; i < lt.point_count; ++i) {
            if (!detail::point_of(lt.point[i], pl, pv[i])) return;
            if (pv[i].lit)
                for (int c = 0; c < 3; ++c) lo[c] += (detail::mul_u64(lt.point[i].kd[c], std::uint64_t(pv[i].dnl)) + 16383) >> 14;
        }
        if (lo[0] + 4 > budget || lo[1] + 4 > budget || lo[2] + 4 > budget) return;
    }
    const normal_cone cone = make_cone(st.n[0], st.n[1], st.n[2]);
    if (!cone.valid) return;
    const std::uint64_t table15 = specular ? table_error15(lt.shininess, spec.bits()) : 0;
    std::uint64_t err[3] = {0, 0, 0};
    // One light: L_c (the light's own L when directional), its turn, and H_c with its turn.
    auto freeze = [&](light_term& d, const vec3_n& l, std::int64_t lturn, std::int64_t dnl) {
        const vec3_n v = pl.view;
        vec3_n h = d.h;
        std::int64_t hturn = 0, dnh = 0;
        if (local_viewer || lturn != 0) {
            h = detail::unit64(std::int64_t(l.x.raw()) + v.x.raw(), std::int64_t(l.y.raw()) + v.y.raw(),
                               std::int64_t(l.z.raw()) + v.z.raw());
            const detail::half_turn ht = detail::half_vector_turn(l, v, lturn + pl.view_turn);
            if (ht.turn >= 16384) return false;
            hturn = ht.turn + 4;
            dnh = hturn + 2 * (3 + (3 * std::int64_t(ht.gain_q8)) / 256 + 1) + 1;
        }
        d.l = l;
        d.h = h;
        const dot_range nl = dot_over_cone(cone, l, lturn);
        const dot_range nh = dot_over_cone(cone, h, hturn);
        detail::add_freeze_error(err, nl, nh.hi + 3, d, lt.shininess, specular, dnl, dnh, table15);
        return true;
    };
    int slot = 0;
    for (int i = 0; i < lt.dir_count; ++i, ++slot)
        if (!freeze(f.lt.dir[slot], lt.dir[i].l, 0, 0)) return;
    if constexpr (points) {
        for (int i = 0; i < lt.point_count; ++i, ++slot) {
            const detail::point_view& p = pv[i];
            if (!freeze(f.lt.dir[slot], detail::unit64(p.d[0], p.d[1], p.d[2]), p.lturn, p.dnl)) return;
        }
    }
    std::uint64_t most = 0;
    for (std::uint64_t e : err) most = e > most ? e : most;
    f.error = most + 4;
}

} // namespace q3d::shade
