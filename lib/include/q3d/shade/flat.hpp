// q3d/shade/flat.hpp - flat shading: the lighting formula once per triangle.
//
// flat_triangle is the triangle hook (geometry/pipeline.hpp) of flat shading: it transforms the
// triangle's three positions to view space (64-bit), takes the face normal (p1 - p0) x (p2 - p0)
// (CCW front faces point towards the viewer), normalises it and evaluates light_at at the centroid,
// then sets the flat_shader's colour. A degenerate face gets normal_default. Per triangle; the spans
// are plain fills (gouraud.hpp: flat_shader).
#pragma once
#include <cstdint>

#include "q3d/geometry/transform.hpp"
#include "q3d/geometry/vertex.hpp"
#include "q3d/math/normalize.hpp"
#include "q3d/shade/evaluate.hpp"
#include "q3d/shade/gouraud.hpp"
#include "q3d/shade/intensity.hpp"
#include "q3d/shade/vertex.hpp"

namespace q3d::shade {

// The flat intensity of triangle (i0, i1, i2): face normal, centroid, light_at. 64-bit setup.
template <unsigned Features, int MaxLights, class Spec>
[[nodiscard]] inline rgb_intensity face_intensity(const mesh& m, const shade_transform& st,
                                                  const lighting<MaxLights>& lt, const Spec& spec,
                                                  std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) {
    const vec4_16 a = transform_vertex(st.xf.model_view, m, i0), b = transform_vertex(st.xf.model_view, m, i1),
                  c = transform_vertex(st.xf.model_view, m, i2);
    std::int64_t e1[3] = {std::int64_t(b.x.raw()) - a.x.raw(), std::int64_t(b.y.raw()) - a.y.raw(),
                                std::int64_t(b.z.raw()) - a.z.raw()};
    std::int64_t e2[3] = {std::int64_t(c.x.raw()) - a.x.raw(), std::int64_t(c.y.raw()) - a.y.raw(),
                                std::int64_t(c.z.raw()) - a.z.raw()};
    // Edges of saturated vertices reach 2^32: halve both until every product fits int64 (no UB; only
    // triangles over 2^15 units long are touched, and the normal's direction barely changes).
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
    for (std::int64_t v : n) mx = (v < 0 ? -v : v) > mx ? (v < 0 ? -v : v) : mx;
    while (mx >= (std::int64_t(1) << 30)) {
        for (std::int64_t& v : n) v /= 2;
        mx /= 2;
    }
    const vec3_n un = normalize(vec3_16{q16_16::from_raw(static_cast<std::int32_t>(n[0])),
                                        q16_16::from_raw(static_cast<std::int32_t>(n[1])),
                                        q16_16::from_raw(static_cast<std::int32_t>(n[2]))});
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

// Triangle hook: sets the flat colour for the triangle about to be drawn.
template <unsigned Features, int MaxLights, class Target, class Depth, class Spec = specular_table>
struct flat_triangle {
    const mesh* m;
    const shade_transform* st;
    const lighting<MaxLights>* lt;
    const Spec* spec;
    flat_shader<Target, Depth>* shader;

    template <int NV>
    bool operator()(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, const clip_vertex<NV>*) const {
        using px = typename Target::pixel_type;
        shader->set_color(pack<px>(face_intensity<Features>(*m, *st, *lt, *spec, i0, i1, i2)));
        return true;
    }
};

// Vertex hook of flat shading: the clip position only.
struct position_vertex {
    const mesh* m;
    const shade_transform* st;
    [[nodiscard]] constexpr clip_vertex<0> operator()(std::uint32_t i) const {
        clip_vertex<0> cv{};
        cv.pos = transform_vertex(st->xf.mvp, *m, i);
        return cv;
    }
};

} // namespace q3d::shade
