// q3d/raster/rasterize.hpp - one screen-space triangle into spans (the conventions: raster/config.hpp).
//
//   status rasterize_triangle(a, b, c, cfg, fn) calls fn(const span<NV>&) once per covered row, top to
//   bottom, each span clipped to cfg.clip. ok also when nothing is covered, the triangle has zero area
//   or is culled (cfg.cull: back culls area2 > 0, front culls area2 < 0). bad_argument, with no call of
//   fn, for sub_bits outside 4..8, a vertex beyond max_vertex_raw(sub_bits) or a varying outside
//   [-32767, 32767]. A shader declaring `uses_depth = false` (span.hpp) gets z = dz = 0 and no depth setup.
//
// Method (exact, no per-pixel edge tests): vertices sorted by y; rows whose centre lies in
// [top.y, bottom.y) are covered (the half-open range is the top half of the top-left rule: a flat top
// edge is in, a flat bottom edge out). The long edge top->bottom bounds one side, top->middle and then
// middle->bottom the other; each side's first pixel per row comes from an exact floor-division DDA
// (edge_dda.hpp). The DDAs start directly at the first row inside cfg.clip, so band rendering does no
// work above the band and gives the same spans. Attributes come from planes (plane.hpp) evaluated per
// span at (x0 + 0.5, y + 0.5) relative to vertex a.
//
// Cost: per triangle 64-bit setup (up to 3 edge inits with two exact divisions each, 3 divisions per
// attribute); per row 32-bit adds and compares for the edges plus two 32x32->32 multiplies per
// attribute; no per-pixel work at all (that is the span shader's).
#pragma once
#include <cstdint>
#include <type_traits>
#include <utility>

#include "q3d/raster/config.hpp"
#include "q3d/raster/edge_dda.hpp"
#include "q3d/raster/int_math.hpp"
#include "q3d/raster/plane.hpp"
#include "q3d/raster/span.hpp"
#include "q3d/status.hpp"

namespace q3d {

// Twice the signed area in subpixel^2 (conventions in config.hpp): < 0 is front-facing. 64-bit.
template <int NV>
[[nodiscard]] constexpr std::int64_t triangle_area2(const screen_vertex<NV>& a, const screen_vertex<NV>& b,
                                                    const screen_vertex<NV>& c) {
    return (std::int64_t(b.x) - a.x) * (std::int64_t(c.y) - a.y) - (std::int64_t(b.y) - a.y) * (std::int64_t(c.x) - a.x);
}

namespace detail {

template <int NV>
[[nodiscard]] constexpr bool vertex_ok(const screen_vertex<NV>& v, std::int64_t lim) {
    if (abs64(v.x) > lim || abs64(v.y) > lim) return false;
    for (int i = 0; i < NV; ++i)
        if (v.v[i] < -32767 || v.v[i] > 32767) return false;
    return true;
}

// The planes of one triangle: depth (biased, see plane.hpp; all zero when the shader does not use
// depth) and NV varyings.
template <int NV, bool Depth>
struct triangle_planes {
    plane z;
    plane v[NV > 0 ? NV : 1];

    constexpr void fill(span<NV>& s) const {
        if constexpr (Depth) {
            s.z = z.at(s.x0, s.y);
            s.dz = as_int32(z.step_x);
        } else {
            s.z = 0;
            s.dz = 0;
        }
        if constexpr (NV == 0) {
            s.v[0] = 0;
            s.dv[0] = 0;
        }
        for (int i = 0; i < NV; ++i) {
            s.v[i] = as_int32(v[i].at(s.x0, s.y));
            s.dv[i] = as_int32(v[i].step_x);
        }
    }
};

template <int NV, bool Depth>
[[nodiscard]] constexpr triangle_planes<NV, Depth> make_triangle_planes(const screen_vertex<NV>& a, const screen_vertex<NV>& b,
                                                                 const screen_vertex<NV>& c, int sub_bits,
                                                                 std::int64_t span_x_px, std::int64_t span_y_px) {
    const plane_frame f = make_plane_frame(a.x, a.y, b.x, b.y, c.x, c.y, sub_bits);
    triangle_planes<NV, Depth> t{};
    if constexpr (Depth) {
        // Bound of the plane error over the bounding box, rounded up (plane.hpp): keeps depth >= exact.
        const std::int64_t z_bias = (2 + span_x_px + span_y_px) / 2;
        t.z = make_plane(f, a.z, b.z, c.z, z_bias);
    }
    for (int i = 0; i < NV; ++i) t.v[i] = make_plane(f, a.v[i], b.v[i], c.v[i], 0);
    return t;
}

// Emits rows [y0, y1) between two edges; `left` and `right` are positioned on row y0.
template <int NV, bool Depth, class SpanFn>
void emit_rows(edge_dda& left, edge_dda& right, std::int32_t y0, std::int32_t y1, const rect& clip,
               const triangle_planes<NV, Depth>& planes, SpanFn& fn) {
    for (std::int32_t y = y0; y < y1; ++y) {
        const std::int32_t x0 = left.x > clip.x0 ? left.x : clip.x0;
        const std::int32_t x1 = right.x < clip.x1 ? right.x : clip.x1;
        if (x0 < x1) {
            span<NV> s;
            s.y = y;
            s.x0 = x0;
            s.x1 = x1;
            planes.fill(s);
            fn(static_cast<const span<NV>&>(s));
        }
        left.step();
        right.step();
    }
}

} // namespace detail

// A span shader may have `void begin_triangle(const screen_vertex<NV>& a, b, c)`: called once per
// triangle that produces spans (after culling and rejection), before its first span.
template <class S, class V, class = void>
struct has_begin_triangle : std::false_type {};
template <class S, class V>
struct has_begin_triangle<S, V, std::void_t<decltype(std::declval<S&>().begin_triangle(
                                    std::declval<const V&>(), std::declval<const V&>(), std::declval<const V&>()))>>
    : std::true_type {};

template <int NV, class SpanFn>
[[nodiscard]] status rasterize_triangle(const screen_vertex<NV>& a, const screen_vertex<NV>& b,
                                        const screen_vertex<NV>& c, const raster_config& cfg, SpanFn&& fn) {
    const int n = cfg.sub_bits;
    if (!valid_sub_bits(n)) return status::bad_argument;
    const std::int64_t lim = max_vertex_raw(n);
    if (!detail::vertex_ok(a, lim) || !detail::vertex_ok(b, lim) || !detail::vertex_ok(c, lim))
        return status::bad_argument;

    // Reject by the bounding box first (cheap, and most triangles miss most bands): the rows whose
    // centre y*S + S/2 lies in [min y, max y) and the columns likewise, ceil((v - S/2) / S) as a shift
    // (arithmetic, see fixed.hpp).
    const std::int64_t s = std::int64_t(1) << n, half = s / 2;
    auto first_at_or_after = [&](std::int64_t v) { return (v - half + s - 1) >> n; };
    const std::int64_t min_y = detail::min64(detail::min64(a.y, b.y), c.y);
    const std::int64_t max_y = detail::max64(detail::max64(a.y, b.y), c.y);
    const std::int64_t y_begin = detail::max64(first_at_or_after(min_y), cfg.clip.y0);
    const std::int64_t y_stop = detail::min64(first_at_or_after(max_y), cfg.clip.y1);
    if (y_begin >= y_stop) return status::ok;
    const std::int64_t min_x = detail::min64(detail::min64(a.x, b.x), c.x);
    const std::int64_t max_x = detail::max64(detail::max64(a.x, b.x), c.x);
    if (first_at_or_after(min_x) >= cfg.clip.x1 || first_at_or_after(max_x) <= cfg.clip.x0) return status::ok;

    const std::int64_t area2 = triangle_area2(a, b, c);
    if (area2 == 0) return status::ok;
    if ((cfg.cull == cull_mode::back && area2 > 0) || (cfg.cull == cull_mode::front && area2 < 0)) return status::ok;

    // Sort by y: v0 top, v2 bottom (ties in any order: the half-open row ranges handle them).
    const screen_vertex<NV>* v0 = &a;
    const screen_vertex<NV>* v1 = &b;
    const screen_vertex<NV>* v2 = &c;
    if (v1->y < v0->y) { const auto* t = v0; v0 = v1; v1 = t; }
    if (v2->y < v1->y) { const auto* t = v1; v1 = v2; v2 = t; }
    if (v1->y < v0->y) { const auto* t = v0; v0 = v1; v1 = t; }
    const std::int64_t y_mid = first_at_or_after(v1->y);

    if constexpr (has_begin_triangle<std::remove_reference_t<SpanFn>, screen_vertex<NV>>::value) fn.begin_triangle(a, b, c);
    constexpr bool depth = span_uses_depth_v<SpanFn>;
    const detail::triangle_planes<NV, depth> planes =
        detail::make_triangle_planes<NV, depth>(a, b, c, n, ((max_x - min_x) >> n) + 1, ((max_y - min_y) >> n) + 1);

    // v1 left of the long edge v0->v2 puts the long edge on the right.
    const std::int64_t cross = (std::int64_t(v2->x) - v0->x) * (std::int64_t(v1->y) - v0->y) -
                               (std::int64_t(v2->y) - v0->y) * (std::int64_t(v1->x) - v0->x);
    const bool long_on_right = cross > 0;

    detail::edge_dda long_edge, short_edge;
    long_edge.init(v0->x, v0->y, v2->x, v2->y, y_begin, n);
    const std::int64_t top_stop = detail::min64(y_mid, y_stop);
    if (y_begin < top_stop) {
        short_edge.init(v0->x, v0->y, v1->x, v1->y, y_begin, n);
        detail::edge_dda& l = long_on_right ? short_edge : long_edge;
        detail::edge_dda& r = long_on_right ? long_edge : short_edge;
        detail::emit_rows(l, r, static_cast<std::int32_t>(y_begin), static_cast<std::int32_t>(top_stop), cfg.clip,
                          planes, fn);
    }
    const std::int64_t bottom_begin = detail::max64(y_mid, y_begin);
    if (bottom_begin < y_stop) {
        // The long edge is on bottom_begin already: stepped there by the top half, or started there.
        short_edge.init(v1->x, v1->y, v2->x, v2->y, bottom_begin, n);
        detail::edge_dda& l = long_on_right ? short_edge : long_edge;
        detail::edge_dda& r = long_on_right ? long_edge : short_edge;
        detail::emit_rows(l, r, static_cast<std::int32_t>(bottom_begin), static_cast<std::int32_t>(y_stop), cfg.clip,
                          planes, fn);
    }
    return status::ok;
}

} // namespace q3d
