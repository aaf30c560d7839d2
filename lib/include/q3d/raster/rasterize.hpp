// q3d/raster/rasterize.hpp - one screen-space triangle into spans (the conventions: raster/config.hpp).
//
//   status rasterize_triangle(a, b, c, cfg, fn) calls fn(const span<NV>&) (span<W> for a shader that
//   reads a window of W varyings, span_window below) once per covered row, top to bottom, each span
//   clipped to cfg.clip. ok also when nothing is covered, the triangle has zero area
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
#include "q3d/raster/plane32.hpp"
#include "q3d/raster/span.hpp"
#include "q3d/status.hpp"

namespace q3d {

// Twice the signed area in subpixel^2 (conventions in config.hpp): < 0 is front-facing. 64-bit.
template <int NV>
[[nodiscard]] constexpr std::int64_t triangle_area2(const screen_vertex<NV>& a, const screen_vertex<NV>& b,
                                                    const screen_vertex<NV>& c) {
    return (std::int64_t(b.x) - a.x) * (std::int64_t(c.y) - a.y) - (std::int64_t(b.y) - a.y) * (std::int64_t(c.x) - a.x);
}

// A span shader may have `void begin_triangle(const screen_vertex<NV>& a, b, c)`: called once per
// triangle that produces spans (after culling and rejection), before its first span.
template <class S, class V, class = void>
struct has_begin_triangle : std::false_type {};
template <class S, class V>
struct has_begin_triangle<S, V, std::void_t<decltype(std::declval<S&>().begin_triangle(
                                    std::declval<const V&>(), std::declval<const V&>(), std::declval<const V&>()))>>
    : std::true_type {};

// It may take the triangle's twice signed area as well, `void begin_triangle(a, b, c, std::int64_t
// area2)` (triangle_area2's value, which the set-up has computed anyway): then that one is called.
template <class S, class V, class = void>
struct has_begin_triangle_area : std::false_type {};
template <class S, class V>
struct has_begin_triangle_area<S, V, std::void_t<decltype(std::declval<S&>().begin_triangle(
                                         std::declval<const V&>(), std::declval<const V&>(), std::declval<const V&>(),
                                         std::int64_t{}))>> : std::true_type {};

// Such a shader may also have `std::uint32_t varyings_used() const`: after begin_triangle, the bit
// mask of the varyings its spans read on this triangle (bit i: v[i]; with a window, v[first + i]).
// The others get no plane set-up (their span values are 0), which saves a shader that picks its work
// per triangle (the adaptive kernel's frozen triangles read the normal, not the position) part of its
// set-up.
template <class S, class = void>
struct has_varyings_used : std::false_type {};
template <class S>
struct has_varyings_used<S, std::void_t<decltype(std::declval<const S&>().varyings_used())>> : std::true_type {};

// And it may read a window of the vertices' varyings: `static constexpr int span_varyings` (W < NV)
// and `int first_varying() const`, asked after begin_triangle. Its spans are then span<W>, the
// varyings [first, first + W) (first clamped into [0, NV - W]; varyings_used's bit i is then
// v[first + i]), and only those get planes and per-row values. The adaptive kernel reads either the
// normal or the vertex lighting, 3 of its 6 varyings: the window halves its rows' plane work
// (docs/shading.md, "Adaptive: three levels under one bound").
template <class S, int NV, class = void>
struct span_window {
    static constexpr int value = NV;
};
template <class S, int NV>
struct span_window<S, NV, std::void_t<decltype(S::span_varyings)>> {
    static constexpr int value = S::span_varyings < NV ? S::span_varyings : NV;
};

namespace detail {

// lim = max_vertex_raw(sub_bits) < 2^31: 32-bit compares.
template <int NV>
[[nodiscard]] constexpr bool vertex_ok(const screen_vertex<NV>& v, std::int32_t lim) {
    if (v.x < -lim || v.x > lim || v.y < -lim || v.y > lim) return false;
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

// The 32-bit set-up is exact for a bounding box of ex x ey subpixels when ex, ey <= 16383 and
// ex*ey <= 2^(30-N): the DDA's |m'| < ex*ey + 2*ey*S < 2^31 (edge_dda.hpp) and plane32.hpp's bounds.
[[nodiscard]] constexpr bool setup_fits32(std::int32_t ex, std::int32_t ey, int sub_bits) {
    return ex <= 16383 && ey <= 16383 && ex * ey <= (std::int32_t(1) << (30 - sub_bits));
}

// Depth bias: the bound of the plane error over the bounding box, rounded up (plane.hpp), so the
// interpolated depth is never below the exact one.
[[nodiscard]] constexpr std::int32_t depth_bias(std::int32_t ex, std::int32_t ey, int sub_bits) {
    return (2 + ((ex >> sub_bits) + 1) + ((ey >> sub_bits) + 1)) / 2;
}

// The plane of a varying the shader does not read (varyings_used): 0 everywhere. Field by field:
// `plane{}` in the set-up loop becomes a memset call on the Cortex-M0 (~60 instructions).
[[nodiscard, gnu::always_inline]] inline plane unused_plane() {
    plane p;
    p.base = 0;
    p.step_x = 0;
    p.step_y = 0;
    p.rx = 0;
    p.ry = 0;
    return p;
}

// A varying's plane on the 32-bit path: make_plane_fast unless exact (raster_config::exact_varyings)
// or its guard fails, then the exact make_plane32.
[[nodiscard]] inline plane varying_plane32(const plane_frame32& f, std::int32_t va, std::int32_t vb, std::int32_t vc,
                                           bool exact) {
    plane p;
    if (!exact && make_plane_fast(f, va, vb, vc, p)) return p;
    return make_plane32(f, va, vb, vc, 0);
}

// Narrow: setup_fits32 holds, so plane32.hpp's reciprocal set-up is exact (used where it is the cheaper,
// and always for the fast varying planes: every CPU computes those alike).
// Not constexpr: `t` is not zeroed first (every plane the shader reads is written below).
template <int NV, bool Depth, bool Narrow>
[[nodiscard]] inline triangle_planes<NV, Depth> make_triangle_planes(const screen_vertex<NV>& a, const screen_vertex<NV>& b,
                                                                 const screen_vertex<NV>& c, std::int32_t area2,
                                                                 int sub_bits, std::int32_t ex, std::int32_t ey,
                                                                 std::uint32_t used = ~0u, bool exact = true) {
    triangle_planes<NV, Depth> t;
    if constexpr (!Depth) t.z = unused_plane();  // unused, but never copied indeterminate
    if constexpr (NV == 0) t.v[0] = unused_plane();
    if (Narrow && (reciprocal_planes || (!exact && NV > 0 && used != 0))) {
        const plane_frame32 f = make_plane_frame32(a.x, a.y, b.x, b.y, c.x, c.y, area2, sub_bits);
        if constexpr (Depth) {
            if constexpr (reciprocal_planes) {
                t.z = make_plane32(f, a.z, b.z, c.z, depth_bias(ex, ey, sub_bits));
            } else {  // 64-bit CPUs: three divisions are fewer instructions (the same plane)
                const plane_frame f64 = make_plane_frame(a.x, a.y, b.x, b.y, c.x, c.y, sub_bits);
                t.z = make_plane(f64, a.z, b.z, c.z, depth_bias(ex, ey, sub_bits));
            }
        }
        for (int i = 0; i < NV; ++i)
            t.v[i] = ((used >> i) & 1u) != 0 ? varying_plane32(f, a.v[i], b.v[i], c.v[i], exact) : unused_plane();
    } else {
        (void)area2;
        const plane_frame f = make_plane_frame(a.x, a.y, b.x, b.y, c.x, c.y, sub_bits);
        if constexpr (Depth) t.z = make_plane(f, a.z, b.z, c.z, depth_bias(ex, ey, sub_bits));
        for (int i = 0; i < NV; ++i) t.v[i] = ((used >> i) & 1u) != 0 ? make_plane(f, a.v[i], b.v[i], c.v[i], 0) : unused_plane();
    }
    return t;
}

// A copy of s with only its varyings [first, first + W): the window's planes are then set up by the
// W-varying make_triangle_planes every shader of W varyings uses. (A second instantiation for the
// window made GCC -O3 keep the plane code out of line: +2 % on an x86-64 gouraud frame, callgrind.)
// Element by element, not a loop (which GCC -Os turns into a memcpy call on the Cortex-M0).
template <int W, int NV, int... I>
[[nodiscard, gnu::always_inline]] inline screen_vertex<W> window_of(const screen_vertex<NV>& s, int first,
                                                                 std::integer_sequence<int, I...>) {
    screen_vertex<W> w;
    w.x = s.x;
    w.y = s.y;
    w.z = s.z;
    ((w.v[I] = s.v[first + I]), ...);
    return w;
}

// The planes of the varyings [first, first + W) of the vertices (all of them when W = NV).
template <int W, bool Depth, bool Narrow, int NV>
[[nodiscard, gnu::always_inline]] inline triangle_planes<W, Depth> window_planes(
    const screen_vertex<NV>& a, const screen_vertex<NV>& b, const screen_vertex<NV>& c, int first, std::int32_t area2,
    int sub_bits, std::int32_t ex, std::int32_t ey, std::uint32_t used, bool exact) {
    if constexpr (W < NV) {
        constexpr auto seq = std::make_integer_sequence<int, W>{};
        return make_triangle_planes<W, Depth, Narrow>(window_of<W>(a, first, seq), window_of<W>(b, first, seq),
                                                      window_of<W>(c, first, seq), area2, sub_bits, ex, ey, used, exact);
    } else {
        (void)first;
        return make_triangle_planes<NV, Depth, Narrow>(a, b, c, area2, sub_bits, ex, ey, used, exact);
    }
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

// Cull, sort, set up and draw rows [y_begin, y_stop) of a triangle whose bounding box is ex x ey
// subpixels; Narrow: every product in 32 bits (setup_fits32 holds), else 64 bits.
template <int NV, bool Narrow, class SpanFn>
[[nodiscard]] status rasterize_setup(const screen_vertex<NV>& a, const screen_vertex<NV>& b, const screen_vertex<NV>& c,
                                     const raster_config& cfg, std::int32_t y_begin, std::int32_t y_stop,
                                     std::int32_t ex, std::int32_t ey, SpanFn& fn) {
    using wide = std::conditional_t<Narrow, std::int32_t, std::int64_t>;
    const int n = cfg.sub_bits;
    // Twice the signed area (triangle_area2), in `wide`: |products| <= ex*ey.
    auto cross = [](const screen_vertex<NV>& p, const screen_vertex<NV>& q, const screen_vertex<NV>& r) {
        return wide(q.x - p.x) * wide(r.y - p.y) - wide(q.y - p.y) * wide(r.x - p.x);
    };
    const wide area2 = cross(a, b, c);
    if (area2 == 0) return status::ok;
    if ((cfg.cull == cull_mode::back && area2 > 0) || (cfg.cull == cull_mode::front && area2 < 0)) return status::ok;

    // Sort by y: v0 top, v2 bottom (ties in any order: the half-open row ranges handle them).
    const screen_vertex<NV>* v0 = &a;
    const screen_vertex<NV>* v1 = &b;
    const screen_vertex<NV>* v2 = &c;
    if (v1->y < v0->y) { const auto* t = v0; v0 = v1; v1 = t; }
    if (v2->y < v1->y) { const auto* t = v1; v1 = v2; v2 = t; }
    if (v1->y < v0->y) { const auto* t = v0; v0 = v1; v1 = t; }
    const std::int32_t y_mid = (v1->y - (std::int32_t(1) << n) / 2 + (std::int32_t(1) << n) - 1) >> n;

    using shader = std::remove_reference_t<SpanFn>;
    constexpr int W = span_window<shader, NV>::value;  // the varyings its spans carry
    constexpr bool with_area = has_begin_triangle_area<shader, screen_vertex<NV>>::value;
    constexpr bool begins = with_area || has_begin_triangle<shader, screen_vertex<NV>>::value;
    static_assert(W == NV || begins, "a window's first varying is asked after begin_triangle");
    std::uint32_t used = ~0u;  // the varyings that get planes
    int first = 0;             // the window's first varying
    if constexpr (begins) {
        if constexpr (with_area) fn.begin_triangle(a, b, c, static_cast<std::int64_t>(area2));
        else fn.begin_triangle(a, b, c);
        if constexpr (has_varyings_used<shader>::value) used = fn.varyings_used();
        if constexpr (W < NV) {
            first = fn.first_varying();
            first = first < 0 ? 0 : (first > NV - W ? NV - W : first);
        }
    }
    constexpr bool depth = span_uses_depth_v<SpanFn>;
    const triangle_planes<W, depth> planes =
        window_planes<W, depth, Narrow>(a, b, c, first, static_cast<std::int32_t>(area2), n, ex, ey, used,
                                        cfg.exact_varyings);

    // v1 left of the long edge v0->v2 puts the long edge on the right.
    const bool long_on_right = cross(*v0, *v1, *v2) < 0;

    edge_dda long_edge, short_edge;
    long_edge.init<wide>(v0->x, v0->y, v2->x, v2->y, y_begin, n);
    const std::int32_t top_stop = y_mid < y_stop ? y_mid : y_stop;
    if (y_begin < top_stop) {
        short_edge.init<wide>(v0->x, v0->y, v1->x, v1->y, y_begin, n);
        edge_dda& l = long_on_right ? short_edge : long_edge;
        edge_dda& r = long_on_right ? long_edge : short_edge;
        emit_rows(l, r, y_begin, top_stop, cfg.clip, planes, fn);
    }
    const std::int32_t bottom_begin = y_mid > y_begin ? y_mid : y_begin;
    if (bottom_begin < y_stop) {
        // The long edge is on bottom_begin already: stepped there by the top half, or started there.
        short_edge.init<wide>(v1->x, v1->y, v2->x, v2->y, bottom_begin, n);
        edge_dda& l = long_on_right ? short_edge : long_edge;
        edge_dda& r = long_on_right ? long_edge : short_edge;
        emit_rows(l, r, bottom_begin, y_stop, cfg.clip, planes, fn);
    }
    return status::ok;
}

} // namespace detail

template <int NV, class SpanFn>
[[nodiscard]] status rasterize_triangle(const screen_vertex<NV>& a, const screen_vertex<NV>& b,
                                        const screen_vertex<NV>& c, const raster_config& cfg, SpanFn&& fn) {
    const int n = cfg.sub_bits;
    if (!valid_sub_bits(n)) return status::bad_argument;
    const std::int32_t lim = max_vertex_raw(n);
    if (!detail::vertex_ok(a, lim) || !detail::vertex_ok(b, lim) || !detail::vertex_ok(c, lim))
        return status::bad_argument;

    // Reject by the bounding box first (cheap, and most triangles miss most bands): the rows whose
    // centre y*S + S/2 lies in [min y, max y) and the columns likewise, ceil((v - S/2) / S) as a shift
    // (arithmetic, see fixed.hpp). Coordinates are checked above, so everything here fits int32.
    const std::int32_t s = std::int32_t(1) << n, half = s / 2;
    auto first_at_or_after = [&](std::int32_t v) { return (v - half + s - 1) >> n; };
    auto min3 = [](std::int32_t p, std::int32_t q, std::int32_t r) { return p < q ? (p < r ? p : r) : (q < r ? q : r); };
    auto max3 = [](std::int32_t p, std::int32_t q, std::int32_t r) { return p > q ? (p > r ? p : r) : (q > r ? q : r); };
    const std::int32_t min_y = min3(a.y, b.y, c.y), max_y = max3(a.y, b.y, c.y);
    const std::int32_t y_first = first_at_or_after(min_y), y_end = first_at_or_after(max_y);
    const std::int32_t y_begin = y_first > cfg.clip.y0 ? y_first : cfg.clip.y0;
    const std::int32_t y_stop = y_end < cfg.clip.y1 ? y_end : cfg.clip.y1;
    if (y_begin >= y_stop) return status::ok;
    const std::int32_t min_x = min3(a.x, b.x, c.x), max_x = max3(a.x, b.x, c.x);
    if (first_at_or_after(min_x) >= cfg.clip.x1 || first_at_or_after(max_x) <= cfg.clip.x0) return status::ok;

    const std::int32_t ex = max_x - min_x, ey = max_y - min_y;
    if (!cfg.wide_setup && detail::setup_fits32(ex, ey, n))
        return detail::rasterize_setup<NV, true>(a, b, c, cfg, y_begin, y_stop, ex, ey, fn);
    return detail::rasterize_setup<NV, false>(a, b, c, cfg, y_begin, y_stop, ex, ey, fn);
}

} // namespace q3d
