// q3d/shade/vertex.hpp - the vertex stage of the shading modes: what each mode puts in the varyings.
//
// Varying layouts (the span shaders read them; |v| <= 32767 as raster/span.hpp requires):
//   smooth (phong, combined, adaptive):  v[0..2] view-space unit normal, q2_14;
//       with point lights or a local viewer also v[3..5] view-space position with
//       position_frac_bits fraction bits (q(16-F).F, saturated to +-32767: keep the scene within
//       +-2^(15-F) units of the eye, +-8 at the default F = 12). In the kernels a position is
//       v >> 8, i.e. 2^-(F+8) units, the units of lighting::point[].p.
//   gouraud: v[0..2] the r, g, b intensity of the lit vertex, 8.7 (<= 32640, rounded to nearest).
//   flat: none; the colour is set per triangle.
// The view-space normal is normal_matrix * n, normalised once per vertex by unit_normal (rsqrt32, <= 1
// LSB): pass the linear part of model_view for rotations and uniform scales, the inverse transpose for
// anything else.
// Mesh without normals: the smooth and gouraud stages use normal_default (+z) for every vertex.
// Cost: per vertex, 64-bit (setup class), never per pixel.
#pragma once
#include <cstdint>

#include "q3d/geometry/transform.hpp"
#include "q3d/geometry/vertex.hpp"
#include "q3d/geometry/wide.hpp"
#include "q3d/math/normalize.hpp"
#include "q3d/math/rsqrt.hpp"
#include "q3d/mesh.hpp"
#include "q3d/shade/evaluate.hpp"

namespace q3d::shade {

inline constexpr int normal_varyings = 3;

template <unsigned Features>
inline constexpr int smooth_varyings = needs_position(Features) ? 6 : 3;
inline constexpr int gouraud_varyings = 3;

struct shade_transform {
    draw_transform xf;      // model_view and mvp, from make_transform (geometry/transform.hpp)
    mat3 normal_matrix;     // raw mesh normal -> view-space direction (any scale)
    int position_frac_bits = default_position_frac_bits;
};

// shade_transform for a rigid or uniformly scaled model: normal_matrix = linear part of model_view.
[[nodiscard]] constexpr shade_transform rigid_shade_transform(const draw_transform& xf, int position_frac_bits = default_position_frac_bits) {
    return {xf, linear_part(xf.model_view), position_frac_bits};
}

// The unit vector of (x, y, z) (any common scale, |c| < 2^62) in q2_14, by rsqrt32 (math/rsqrt.hpp):
// the vector is scaled by a power of two so its largest |component| lies in [2^29, 2^30) (truncating:
// relative 2^-29), the top 32 bits of its squared length go to rsqrt32 (relative error < 2^-15.40,
// the dropped low bits 2^-28), and each component c * m is rounded to nearest once. Error per
// component against the exact unit vector: bound 0.88 LSB (0.38 from rsqrt32 plus the final 0.5),
// measured 0.759 LSB (tests/geometry/test_vertex_normal.cpp, 10^6 seeded random vectors); never more
// than 1 LSB from the correctly rounded value. 32-bit operations only after the scaling (wide.hpp's
// sum_squares_hi30 and mul_round_shift_split: twelve 16x16 MULS, one CLZ, no 64-bit product, shift
// or division; the same results as the 64-bit form, tests/geometry/test_vertex_normal.cpp).
// normalize()'s bit-by-bit isqrt64 and three 64-bit divisions (0.5 LSB) cost ~10x as much.
// The zero vector gives normal_default.
[[nodiscard]] inline vec3_n unit_normal(std::int64_t x, std::int64_t y, std::int64_t z) {
    const std::int64_t in[3] = {x, y, z};
    // The largest bit length is that of the OR of the magnitudes (one count instead of three).
    std::uint64_t any = 0;
    for (const std::int64_t v : in) any |= q3d::detail::magnitude(v);
    const int bits = geo::bit_length(static_cast<std::int64_t>(any));
    if (bits == 0) return normal_default;
    std::int32_t c[3];  // (no zero fill: a memset call on the M0)
    for (int i = 0; i < 3; ++i)
        c[i] = bits > 30 ? geo::shr_to_int32(in[i], bits - 30)
                         : static_cast<std::int32_t>(in[i]) * (std::int32_t(1) << (30 - bits));
    // 1/sqrt(len2) = 1/sqrt(hi * 2^30) = m * 2^-(shift + 15); c * 2^14 / |c| = c * m * 2^-(shift + 1).
    const scaled_u16 r = rsqrt32(geo::sum_squares_hi30(c));  // in [2^28, 3 * 2^30)
    const int sh = r.shift + 1;  // 16..32
    const auto unit = [&](int i) {
        const std::int32_t v = geo::mul_round_shift_split(c[i], r.m, sh);
        return q2_14::from_raw(static_cast<std::int16_t>(v < -16384 ? -16384 : (v > 16384 ? 16384 : v)));
    };
    return {unit(0), unit(1), unit(2)};
}

// The view-space unit normal of vertex i (normal_default when the mesh has none): the exact 64-bit
// product normal_matrix * n (wide.hpp's dot_32x16), then unit_normal.
[[nodiscard]] inline vec3_n view_normal(const mesh& m, const shade_transform& st, std::uint32_t i) {
    if (m.normals == nullptr) return normal_default;
    const std::int16_t* n = m.normals + 3 * static_cast<std::size_t>(i);
    std::int64_t r[3];
    for (int row = 0; row < 3; ++row) {
        const std::int32_t mr[3] = {st.normal_matrix.m[row][0].raw(), st.normal_matrix.m[row][1].raw(),
                                    st.normal_matrix.m[row][2].raw()};
        r[row] = geo::dot_32x16(mr, n);  // direction only: any common scale will do
    }
    return unit_normal(r[0], r[1], r[2]);
}

// The view-space position of vertex i in kernel units 2^-(F+8), and the saturated varying (q(16-F).F).
struct view_point {
    std::int32_t kernel[3];
    std::int32_t varying[3];
};

[[nodiscard]] constexpr view_point view_position(const mesh& m, const shade_transform& st, std::uint32_t i) {
    const vec4_16 p = transform_vertex(st.xf.model_view, m, i);
    const std::int32_t raw[3] = {p.x.raw(), p.y.raw(), p.z.raw()};
    view_point out{};
    for (int c = 0; c < 3; ++c) {
        const std::int64_t k = q3d::detail::shr_round(raw[c], 16 - (st.position_frac_bits + 8));
        out.kernel[c] = static_cast<std::int32_t>(k > INT32_MAX ? INT32_MAX : (k < -INT32_MAX ? -INT32_MAX : k));
        const std::int64_t v = q3d::detail::shr_round(raw[c], 16 - st.position_frac_bits);
        out.varying[c] = static_cast<std::int32_t>(v > 32767 ? 32767 : (v < -32767 ? -32767 : v));
    }
    return out;
}

// Vertex hook of the smooth modes (geometry/pipeline.hpp): clip position, normal (and position).
template <unsigned Features>
struct smooth_vertex {
    static constexpr int nv = smooth_varyings<Features>;
    const mesh* m;
    const shade_transform* st;
    bool small = false;  // rows_are_small(st->xf.mvp), once per draw (false: the checked rows)

    [[nodiscard]] constexpr clip_vertex<nv> operator()(std::uint32_t i) const {
        // Built whole (no value-initialised temporary: at -Os a memset call per vertex on the M0).
        const vec4_16 pos = transform_vertex(st->xf.mvp, *m, i, small);
        const vec3_n n = view_normal(*m, *st, i);
        if constexpr (nv == 6) {
            const view_point p = view_position(*m, *st, i);
            return {pos, {n.x.raw(), n.y.raw(), n.z.raw(), p.varying[0], p.varying[1], p.varying[2]}};
        } else {
            return {pos, {n.x.raw(), n.y.raw(), n.z.raw()}};
        }
    }
    // The same in two parts, for frame_vertex memory's deferred varyings (geometry/frame_vertex.hpp).
    [[nodiscard]] constexpr vec4_16 position(std::uint32_t i) const { return transform_vertex(st->xf.mvp, *m, i, small); }
    constexpr void varyings(std::uint32_t i, std::int32_t* v) const {
        const vec3_n n = view_normal(*m, *st, i);
        v[0] = n.x.raw();
        v[1] = n.y.raw();
        v[2] = n.z.raw();
        if constexpr (nv == 6) {
            const view_point p = view_position(*m, *st, i);
            for (int c = 0; c < 3; ++c) v[3 + c] = p.varying[c];
        }
    }
};

// Vertex hook of gouraud: the lighting formula evaluated at the vertex, as 8.7 intensities.
template <unsigned Features, int MaxLights, class Spec = specular_table>
struct gouraud_vertex {
    const mesh* m;
    const shade_transform* st;
    const lighting<MaxLights>* lt;
    const Spec* spec;
    bool small = false;  // rows_are_small(st->xf.mvp), once per draw (false: the checked rows)

    [[nodiscard]] clip_vertex<gouraud_varyings> operator()(std::uint32_t i) const {
        const rgb_intensity I = lit(i);
        // Built whole (no value-initialised temporary: a memset call per vertex on the M0).
        return {position(i),
                {static_cast<std::int32_t>((I.r + 256u) >> 9), static_cast<std::int32_t>((I.g + 256u) >> 9),
                 static_cast<std::int32_t>((I.b + 256u) >> 9)}};
    }
    // The same in two parts, for frame_vertex memory's deferred varyings (geometry/frame_vertex.hpp).
    [[nodiscard]] vec4_16 position(std::uint32_t i) const { return transform_vertex(st->xf.mvp, *m, i, small); }
    void varyings(std::uint32_t i, std::int32_t* v) const {
        const rgb_intensity I = lit(i);
        v[0] = static_cast<std::int32_t>((I.r + 256u) >> 9);  // 8.16 -> 8.7, rounded
        v[1] = static_cast<std::int32_t>((I.g + 256u) >> 9);
        v[2] = static_cast<std::int32_t>((I.b + 256u) >> 9);
    }

private:
    [[nodiscard]] rgb_intensity lit(std::uint32_t i) const {
        const vec3_n n = view_normal(*m, *st, i);
        std::int32_t p[3] = {0, 0, 0};
        if constexpr (needs_position(Features)) {
            const view_point vp = view_position(*m, *st, i);
            for (int c = 0; c < 3; ++c) p[c] = vp.kernel[c];
        }
        return light_at<Features>(*lt, *spec, n, p);
    }
};

} // namespace q3d::shade
