// q3d/geometry/transform.hpp - the per-draw matrices and the per-vertex position transform.
//
// make_transform composes, once per draw, the matrices that take a mesh's raw q2_14 positions
// (value = raw / 16384) straight to view and clip space, the mesh scale folded in:
//     model_view = view * model * diag(scale, scale, scale, 1)
//     mvp        = projection * model_view
// (column vectors, p' = M p, see mat.hpp). Each product rounds every element once to nearest
// (q16_16, 2^-17 absolute), so a mesh scale far below 1 costs relative precision in the folded matrix:
// keep meshes' scale and the scene's units near 1 (a vertex is then within a few 2^-16 of exact).
//
// transform_point applies such a matrix to one q2_14 position with an exact 64-bit sum and one rounding
// (to nearest, ties toward +infinity), saturating to the q16_16 range instead of wrapping, so an
// absurdly distant vertex is pinned to the edge of the range, never wrapped to the other side.
// Measured (tests/geometry/test_transform.cpp, 10^5 seeded random matrices and positions): within
// 0.5 LSB of the exact product, i.e. correctly rounded.
// Cost: 12 multiplies of 32x16 -> 64 bits per vertex (per-vertex work; never per pixel); on ARMv6-M
// each is two 32-bit MULS and the rounding and saturation work on the split sums (wide.hpp's
// dot_32x16_q14_split), no __aeabi_lmul call and no 64-bit shift.
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/geometry/wide.hpp"
#include "q3d/mat.hpp"
#include "q3d/mesh.hpp"
#include "q3d/vec.hpp"

namespace q3d {

struct draw_transform {
    mat4 model_view;  // raw mesh position -> view space (for the shading code: normals, lights)
    mat4 mvp;         // raw mesh position -> clip space
};

// diag(s, s, s, 1).
[[nodiscard]] constexpr mat4 scale_matrix(q16_16 s) {
    mat4 r = identity4();
    r.m[0][0] = r.m[1][1] = r.m[2][2] = s;
    return r;
}

// A translation by t.
[[nodiscard]] constexpr mat4 translation_matrix(vec3_16 t) {
    mat4 r = identity4();
    r.m[0][3] = t.x;
    r.m[1][3] = t.y;
    r.m[2][3] = t.z;
    return r;
}

[[nodiscard]] constexpr draw_transform make_transform(const mesh& m, const mat4& model, const mat4& view,
                                                      const mat4& projection) {
    draw_transform t{};
    t.model_view = view * (model * scale_matrix(m.scale));
    t.mvp = projection * t.model_view;
    return t;
}

// Row i of M * (x, y, z, 1) for a q2_14 position p[0..3), in q16_16. q16_16 * q2_14 has 30 fraction
// bits; the translation column is lifted to match.
[[nodiscard]] constexpr q16_16 transform_row(const mat4& m, const std::int16_t* p, int i) {
    const std::int32_t r[3] = {m.m[i][0].raw(), m.m[i][1].raw(), m.m[i][2].raw()};
    return q16_16::from_raw(geo::dot_32x16_q14(r, p, m.m[i][3].raw()));
}

// M * (x, y, z, 1) for a q2_14 position p[0..3); result in q16_16. (Built whole, no zero-filled
// array: at -Os a memset call on the M0.)
[[nodiscard]] constexpr vec4_16 transform_point(const mat4& m, const std::int16_t* p) {
    return {transform_row(m, p, 0), transform_row(m, p, 1), transform_row(m, p, 2), transform_row(m, p, 3)};
}

// The x, y, z rows of transform_point(m, p) (the same values; w not computed: a face normal or a
// centroid needs no w).
[[nodiscard]] constexpr vec3_16 transform_point_xyz(const mat4& m, const std::int16_t* p) {
    return {transform_row(m, p, 0), transform_row(m, p, 1), transform_row(m, p, 2)};
}

// Vertex i of mesh m through M (m.positions must hold it).
[[nodiscard]] constexpr vec4_16 transform_vertex(const mat4& m, const mesh& me, std::uint32_t i) {
    return transform_point(m, me.positions + 3 * static_cast<std::size_t>(i));
}

// Whether the first `rows` rows of m all satisfy geo::row_is_small (entries below 32.0, translation
// within 2^14 units: every rotation and moderate scale of a fitted mesh). Once per draw: the vertex
// hooks keep it, so the per-vertex rows skip the range checks.
[[nodiscard]] constexpr bool rows_are_small(const mat4& m, int rows = 4) {
    bool small = true;
    for (int r = 0; r < rows; ++r) {
        const std::int32_t a[3] = {m.m[r][0].raw(), m.m[r][1].raw(), m.m[r][2].raw()};
        small = small && geo::row_is_small(a, m.m[r][3].raw());
    }
    return small;
}

// Row r of m by dot_32x16_q14_small, inline (a call per row costs a third of the row on the M0).
[[nodiscard, gnu::always_inline]] constexpr inline q16_16 small_row(const mat4& m, const std::int16_t* p, int r) {
    const std::int32_t a[3] = {m.m[r][0].raw(), m.m[r][1].raw(), m.m[r][2].raw()};
    return q16_16::from_raw(geo::dot_32x16_q14_small(a, p, m.m[r][3].raw()));
}

// transform_vertex, for an m with rows_are_small(m) when `small` (else transform_vertex itself): the
// same values, each row by the inline dot_32x16_q14_small (six MULS; exact there, wide.hpp).
[[nodiscard]] constexpr vec4_16 transform_vertex(const mat4& m, const mesh& me, std::uint32_t i, bool small) {
    const std::int16_t* p = me.positions + 3 * static_cast<std::size_t>(i);
    if (!small) return transform_point(m, p);
    return {small_row(m, p, 0), small_row(m, p, 1), small_row(m, p, 2), small_row(m, p, 3)};
}

} // namespace q3d
