// q3d/shade/flat.hpp - flat shading: the lighting formula once per triangle.
//
// flat_triangle is the triangle hook (geometry/pipeline.hpp) of flat shading. The flat_shader's colour
// is face_intensity: the triangle's three positions in view space (64-bit), the face normal
// (p1 - p0) x (p2 - p0) (CCW front faces point towards the viewer), normalised, light_at at the
// centroid - evaluated only for triangles that reach a pixel. A degenerate face gets
// normal_default. Per drawn triangle; the spans are plain fills (gouraud.hpp: flat_shader).
#pragma once
#include <cstdint>

#include "q3d/geometry/transform.hpp"
#include "q3d/geometry/vertex.hpp"
#include "q3d/geometry/wide.hpp"
#include "q3d/math/bits.hpp"
#include "q3d/math/clamp.hpp"
#include "q3d/math/normalize.hpp"
#include "q3d/math/rsqrt.hpp"
#include "q3d/shade/evaluate.hpp"
#include "q3d/shade/gouraud.hpp"
#include "q3d/shade/intensity.hpp"
#include "q3d/shade/vertex.hpp"

namespace q3d::shade {

// The face normal (b - a) x (c - a) of three view-space positions, each component brought below 2^30
// (halved, truncating toward zero, as many times as the largest needs). Edges of saturated vertices
// reach 2^32: then both edges are halved until every product fits int64 (no UB; only triangles over
// 2^15 units long are touched, and the normal's direction barely changes). When every edge component
// lies in [-2^15, 2^15) (0.5 units: every triangle of a usual mesh) it is the same computation in
// int32 (no __aeabi_lmul and no 64-bit compare on the M0).
namespace detail {
// |v| < 2^(bits-1) as one unsigned compare of the biased value (for an OR of several).
[[nodiscard]] constexpr std::uint32_t biased30(std::int32_t v) { return static_cast<std::uint32_t>(v) + (1u << 30); }
[[nodiscard]] constexpr std::uint32_t biased15(std::int32_t v) { return static_cast<std::uint32_t>(v) + (1u << 15); }
// face_cross for any coordinates, in 64 bits: the edges halved until they fit 31 bits, the cross
// product halved until it fits 30 (face_cross's definition; its int32 path gives the same values).
inline void face_cross_wide(const vec3_16& a, const vec3_16& b, const vec3_16& c, std::int32_t out[3]) {
    std::int64_t e1[3] = {std::int64_t(b.x.raw()) - a.x.raw(), std::int64_t(b.y.raw()) - a.y.raw(),
                          std::int64_t(b.z.raw()) - a.z.raw()};
    std::int64_t e2[3] = {std::int64_t(c.x.raw()) - a.x.raw(), std::int64_t(c.y.raw()) - a.y.raw(),
                          std::int64_t(c.z.raw()) - a.z.raw()};
    std::int64_t em = 0;
    for (int k = 0; k < 3; ++k) {
        const std::int64_t a1 = e1[k] < 0 ? -e1[k] : e1[k], a2 = e2[k] < 0 ? -e2[k] : e2[k];
        em = a1 > em ? a1 : em;
        em = a2 > em ? a2 : em;
    }
    for (; em >= (std::int64_t(1) << 31); em /= 2)
        for (int k = 0; k < 3; ++k) {
            e1[k] /= 2;
            e2[k] /= 2;
        }
    std::int64_t n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    // Bring the cross product (up to ~2^66 in theory, far less in practice) into q16_16 raw range.
    std::int64_t mx = 0;
    for (std::int64_t x : n) mx = (x < 0 ? -x : x) > mx ? (x < 0 ? -x : x) : mx;
    while (mx >= (std::int64_t(1) << 30)) {
        for (std::int64_t& x : n) x /= 2;
        mx /= 2;
    }
    for (int k = 0; k < 3; ++k) out[k] = static_cast<std::int32_t>(n[k]);
}
} // namespace detail

inline void face_cross(const vec3_16& a, const vec3_16& b, const vec3_16& c, std::int32_t out[3]) {
    // Every coordinate in [-2^30, 2^30): the edges fit int32; every edge in [-2^15, 2^15): products
    // within [-(2^30 - 2^15), 2^30], cross product within +-(2^31 - 2^15): all int32, and no halving
    // of the edges (that needs 2^31). The same values as face_cross_wide. Written out (no arrays, no
    // loops): at -Os on the M0 the arrays lived on the stack, ~270 instructions a face.
    using detail::biased15;
    using detail::biased30;
    const std::int32_t ax = a.x.raw(), ay = a.y.raw(), az = a.z.raw();
    const std::uint32_t coords = biased30(ax) | biased30(ay) | biased30(az) | biased30(b.x.raw()) |
                                 biased30(b.y.raw()) | biased30(b.z.raw()) | biased30(c.x.raw()) |
                                 biased30(c.y.raw()) | biased30(c.z.raw());
    if (coords < (1u << 31)) {
        const std::int32_t ux = b.x.raw() - ax, uy = b.y.raw() - ay, uz = b.z.raw() - az;
        const std::int32_t vx = c.x.raw() - ax, vy = c.y.raw() - ay, vz = c.z.raw() - az;
        const std::uint32_t edges =
            biased15(ux) | biased15(uy) | biased15(uz) | biased15(vx) | biased15(vy) | biased15(vz);
        if (edges < (1u << 16)) {
            const std::int32_t n0 = uy * vz - uz * vy, n1 = uz * vx - ux * vz, n2 = ux * vy - uy * vx;
            // Below 2^30 in magnitude (the OR of the magnitudes): as is; else halved (rare).
            if ((abs_u32(n0) | abs_u32(n1) | abs_u32(n2)) < (1u << 30)) {
                out[0] = n0;
                out[1] = n1;
                out[2] = n2;
                return;
            }
            std::int32_t n[3] = {n0, n1, n2};
            std::int32_t mx = 0;
            for (const std::int32_t x : n) mx = (x < 0 ? -x : x) > mx ? (x < 0 ? -x : x) : mx;
            for (; mx >= (std::int32_t(1) << 30); mx /= 2)
                for (std::int32_t& x : n) x /= 2;
            for (int k = 0; k < 3; ++k) out[k] = n[k];
            return;
        }
    }
    detail::face_cross_wide(a, b, c, out);
}

// normalize(vec3_16{n}) (math/normalize.hpp: prescale to [2^29, 2^30), isqrt64 of the squared
// length, three divisions rounded to nearest with ties away from zero) with the same result from
// 32-bit products: geometry/wide.hpp's sum_squares_split (nine 16x16 MULS), one rsqrt32 of its top
// 32 bits, and from it isqrt62_newton (estimate, Newton step, exact correction) and three
// unit_fraction14_newton (a product by the same reciprocal, checked exactly; |c| <= floor(sqrt(s)) =
// len, so n <= d holds). No division, no bit loop: on the M0 ~460 instructions a face instead of
// the digit loops' ~1,210 (./build.sh m0-profile flat bunny: face_unit_normal with its lambda,
// rsqrt32 and __clzsi2). Exact (tests/geometry/test_flat_normal.cpp against normalize()).
[[nodiscard]] inline vec3_n face_unit_normal(const std::int32_t n[3]) {
    std::uint32_t mx = 0;
    for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = n[i] < 0 ? 0u - static_cast<std::uint32_t>(n[i]) : static_cast<std::uint32_t>(n[i]);
        mx = a > mx ? a : mx;
    }
    if (mx == 0) return normal_default;
    const int sh = clz32(mx) - 2;  // mx <= 2^31: -2..29
    std::int32_t c[3];
    for (int i = 0; i < 3; ++i) c[i] = sh >= 0 ? n[i] * (std::int32_t(1) << sh) : n[i] >> -sh;
    const std::uint64_t s = geo::sum_squares_split(c);                     // in [2^58, 3 * 2^60]
    const scaled_u16 inv = rsqrt32(static_cast<std::uint32_t>(s >> 30));  // ~2^15 / sqrt(s)
    const std::uint32_t len = geo::isqrt62_newton(s, inv);                 // in [2^29, 2^31)
    const auto unit = [&](std::int32_t v) __attribute__((always_inline)) {  // a call per component otherwise
        const std::uint32_t a = v < 0 ? 0u - static_cast<std::uint32_t>(v) : static_cast<std::uint32_t>(v);
        const std::int32_t q = static_cast<std::int32_t>(geo::unit_fraction14_newton(a, len, inv));  // <= 2^14
        return q2_14::from_raw(static_cast<std::int16_t>(v < 0 ? -q : q));
    };
    return {unit(c[0]), unit(c[1]), unit(c[2])};
}

// The view-space x, y, z of a face's corners.
struct face_corners {
    vec3_16 a, b, c;
};

// The view-space x, y, z of corners i0, i1, i2: transform_point_xyz(model_view, position) each, the
// same values. When every row of model_view is small (`small`: rows_are_small(mv, 3), transform.hpp,
// which the caller computes once per draw) the nine rows are small_row, inline (no call and no range
// logic per row); else transform_point_xyz. Built whole (an array of vec3_16 would be zero-filled
// first: a memset call on the M0). The overload without `small` checks the rows itself.
[[nodiscard]] inline face_corners face_positions(const mesh& m, const mat4& mv, bool small, std::uint32_t i0,
                                                 std::uint32_t i1, std::uint32_t i2) {
    const std::int16_t* pa = m.positions + 3 * static_cast<std::size_t>(i0);
    const std::int16_t* pb = m.positions + 3 * static_cast<std::size_t>(i1);
    const std::int16_t* pc = m.positions + 3 * static_cast<std::size_t>(i2);
    if (!small) return {transform_point_xyz(mv, pa), transform_point_xyz(mv, pb), transform_point_xyz(mv, pc)};
    return {{small_row(mv, pa, 0), small_row(mv, pa, 1), small_row(mv, pa, 2)},
            {small_row(mv, pb, 0), small_row(mv, pb, 1), small_row(mv, pb, 2)},
            {small_row(mv, pc, 0), small_row(mv, pc, 1), small_row(mv, pc, 2)}};
}
[[nodiscard]] inline face_corners face_positions(const mesh& m, const mat4& mv, std::uint32_t i0, std::uint32_t i1,
                                                 std::uint32_t i2) {
    return face_positions(m, mv, rows_are_small(mv, 3), i0, i1, i2);
}

// The flat intensity of triangle (i0, i1, i2): face normal, centroid, light_at. Per drawn triangle.
template <unsigned Features, int MaxLights, class Spec>
[[nodiscard]] inline rgb_intensity face_intensity(const mesh& m, const shade_transform& st,
                                                  const lighting<MaxLights>& lt, const Spec& spec,
                                                  std::uint32_t i0, std::uint32_t i1, std::uint32_t i2,
                                                  bool small_rows) {
    // View-space x, y, z only (w is not used): 9 rows instead of 12.
    const face_corners f = face_positions(m, st.xf.model_view, small_rows, i0, i1, i2);
    const vec3_16 &a = f.a, &b = f.b, &c = f.c;
    std::int32_t n[3];
    face_cross(a, b, c, n);
    const vec3_n un = face_unit_normal(n);
    std::int32_t p[3] = {0, 0, 0};
    if constexpr (needs_position(Features)) {
        const std::int64_t sum[3] = {std::int64_t(a.x.raw()) + b.x.raw() + c.x.raw(),
                                     std::int64_t(a.y.raw()) + b.y.raw() + c.y.raw(),
                                     std::int64_t(a.z.raw()) + b.z.raw() + c.z.raw()};
        for (int k = 0; k < 3; ++k) {
            // centroid (sum / 3, q16_16) in kernel units 2^-(F+8).
            // Saturated to +-(2^31 - 1) as view_position does (a centroid beyond it would truncate).
            const std::int64_t q = q3d::detail::shr_round(sum[k], 16 - (st.position_frac_bits + 8)) / 3;
            p[k] = static_cast<std::int32_t>(q > INT32_MAX ? INT32_MAX : (q < -INT32_MAX ? -INT32_MAX : q));
        }
    }
    return light_at<Features>(lt, spec, un, p);
}

// Triangle hook: names the triangle about to be drawn; the shader computes its colour at the
// triangle's first span (flat_shader::defer_color), so back faces and triangles that cover no pixel
// centre skip the lighting. The colour is the same as computing it here: a function of the triangle.
template <unsigned Features, int MaxLights, class Target, class Depth, class Spec = specular_table>
struct flat_triangle {
    const mesh* m;
    const shade_transform* st;
    const lighting<MaxLights>* lt;
    const Spec* spec;
    flat_shader<Target, Depth>* shader;
    bool small_rows = false;  // rows_are_small(st->xf.model_view, 3), once per draw (false: checked rows)

    using pixel_type = typename Target::pixel_type;
    static pixel_type color_of(const void* self, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) {
        const auto& t = *static_cast<const flat_triangle*>(self);
        return pack<pixel_type>(face_intensity<Features>(*t.m, *t.st, *t.lt, *t.spec, i0, i1, i2, t.small_rows));
    }

    template <int NV>
    bool operator()(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, const clip_vertex<NV>*) const {
        shader->defer_color(&color_of, this, i0, i1, i2);
        return true;
    }
};

// Vertex hook of flat shading: the clip position only.
struct position_vertex {
    const mesh* m;
    const shade_transform* st;
    bool small = false;  // rows_are_small(st->xf.mvp), once per draw (false: the checked rows)
    [[nodiscard]] constexpr clip_vertex<0> operator()(std::uint32_t i) const {
        return {transform_vertex(st->xf.mvp, *m, i, small), {0}};  // built whole: no memset
    }
};

} // namespace q3d::shade
