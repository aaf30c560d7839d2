// q3d/geometry/pipeline.hpp - the mesh draw loop: vertex stage, clip, project, cull, rasterize.
//
//   status s = q3d::draw_indexed<NV>(mesh, cfg, vertex, triangle, span, cache);
//
// Hooks (any callables; the shading code supplies them):
//   vertex(std::uint32_t i) -> clip_vertex<NV>
//       Clip-space position (typically transform_vertex(xf.mvp, mesh, i), see transform.hpp) and the NV
//       varyings of vertex i (|v| <= 32767: a view-space normal component, an intensity, ...).
//   triangle(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, const clip_vertex<NV>* v) -> bool
//       Once per triangle that is not trivially outside the view volume (all three vertices outside one
//       plane), before clipping and culling; v[0..3) are its three vertices. Per-triangle setup (a flat
//       colour, the adaptive segment size k) goes here; returning false skips the triangle.
//       accept_all is the hook that does nothing.
//   span(const span<NV>&)
//       The span shader (raster/span.hpp), called by the rasterizer for every covered row segment,
//       already clipped to cfg.raster.clip intersected with the viewport.
//
// What happens to a triangle:
//   1. its three clip vertices (from the cache, or three vertex() calls);
//   2. trivial reject on the outcodes; the triangle hook;
//   3. homogeneous clipping against near, far and the guard band (clip.hpp), only when an outcode is set;
//   4. perspective divide + viewport to subpixel coordinates, depth to uint16 (viewport.hpp);
//   5. back-face culling on the signed screen area of the whole clipped polygon (y down: area2 < 0 is
//      front-facing, CCW on the glass, as the rasterizer decides it). A polygon of zero area is not
//      drawn. The polygon is split into triangles that never overlap (triangulate.hpp: a fan when it is
//      convex, ear clipping when subpixel rounding bent it) and each goes to rasterize_triangle with the
//      cull mode that drops only the opposite orientation.
//
// Vertex cache: with `cache` (caller-owned, m.vertex_count entries, sizeof(clip_vertex<NV>) = 16 + 4*NV
// bytes each) every vertex is transformed exactly once, in index order, before any triangle; without it
// (nullptr) vertex() runs for every triangle corner: 3 * triangle_count calls, about 6x the work on a
// closed mesh (T ~ 2V), but no RAM. The cache costs 24 bytes a vertex at NV = 2 (a 1000-vertex mesh:
// 24 KB), so on small MCUs the no-cache path is the one that fits.
//
// Errors (nothing is drawn): status::bad_argument for null indices with triangles, more than 65536
// vertices, an index >= vertex_count, a non-positive viewport or a sub_bits the rasterizer rejects;
// status::viewport_too_large when the viewport does not fit the rasterizer's range (see viewport.hpp).
// A status other than ok from the rasterizer stops the draw and is returned.
//
// Cost classes: steps 1-5 are per-vertex / per-triangle work and use 64-bit arithmetic; the per-pixel
// work is the rasterizer's and the span shader's (32-bit only).
// Stack: the clip polygons and projected vertices live on the stack: draw_indexed<2> takes 1240 bytes
// on a Cortex-M0+ (arm-none-eabi-g++ -Os -fstack-usage), plus 400 for rasterize_triangle.
// Measured on the host (bench/bench_geometry.cpp, callgrind, 24x48 sphere of 2304 triangles at 240x240,
// a span sink that only counts): about 1480 instructions per mesh triangle without a cache, 1210 with
// one (half the triangles culled); a vertex transform is about 110 instructions.
#pragma once
#include <cstdint>

#include "q3d/geometry/clip.hpp"
#include "q3d/geometry/transform.hpp"
#include "q3d/geometry/triangulate.hpp"
#include "q3d/geometry/vertex.hpp"
#include "q3d/geometry/viewport.hpp"
#include "q3d/mesh.hpp"
#include "q3d/raster/rasterize.hpp"
#include "q3d/raster/span.hpp"
#include "q3d/status.hpp"
#include "q3d/target.hpp"

namespace q3d {

struct draw_config {
    // sub_bits, the clip rectangle in frame pixels (the whole target, or the current band when rendering
    // in bands; it must lie inside the target) and the cull mode of this draw.
    raster_config raster;
    // The viewport in frame pixels: NDC [-1, 1]^2 maps onto [viewport_x, viewport_x + width) x
    // [viewport_y, viewport_y + height). Nothing outside it is drawn.
    int viewport_x = 0, viewport_y = 0, width = 0, height = 0;
};

// The triangle hook that accepts every triangle.
struct accept_all {
    template <int NV>
    constexpr bool operator()(std::uint32_t, std::uint32_t, std::uint32_t, const clip_vertex<NV>*) const {
        return true;
    }
};

// Checks the mesh's index data (null pointer, count, every index < vertex_count). O(triangle_count).
[[nodiscard]] status validate_indices(const mesh& m);

namespace geo {

// Steps 4 and 5 for a clipped polygon poly[0..n).
template <int NV, class SpanFn>
[[nodiscard]] status draw_polygon(const clip_vertex<NV>* poly, int n, const viewport& vp, const raster_config& rc,
                                  SpanFn& span) {
    screen_vertex<NV> sv[max_clip_capacity]{};
    int idx[max_clip_capacity]{};
    for (int i = 0; i < n; ++i) {
        if (!project_vertex(poly[i], vp, rc.sub_bits, sv[i])) return status::ok;
        idx[i] = i;
    }
    if (n > 3) n = drop_flat_vertices(sv, idx, n);
    if (n < 3) return status::ok;
    std::int64_t area = 0;
    for (int i = 1; i + 1 < n; ++i) area += triangle_area2(sv[idx[0]], sv[idx[i]], sv[idx[i + 1]]);
    if (area == 0) return status::ok;
    const bool front = area < 0;
    if ((rc.cull == cull_mode::back && !front) || (rc.cull == cull_mode::front && front)) return status::ok;
    raster_config fan = rc;
    fan.cull = front ? cull_mode::back : cull_mode::front;
    return triangulate(sv, idx, n, front ? -1 : 1,
                       [&](const screen_vertex<NV>& a, const screen_vertex<NV>& b, const screen_vertex<NV>& c) {
                           return rasterize_triangle(a, b, c, fan, span);
                       });
}

} // namespace geo

template <int NV, class VertexFn, class TriangleFn, class SpanFn>
[[nodiscard]] status draw_indexed(const mesh& m, const draw_config& cfg, VertexFn&& vertex, TriangleFn&& triangle,
                                  SpanFn&& span, clip_vertex<NV>* cache = nullptr) {
    status s = validate_indices(m);
    if (s != status::ok) return s;
    const viewport vp{cfg.viewport_x, cfg.viewport_y, cfg.width, cfg.height};
    guard_band g{};
    s = make_guard_band(cfg.raster.sub_bits, vp, g);
    if (s != status::ok) return s;
    raster_config rc = cfg.raster;
    rc.clip = intersect(rc.clip, vp.bounds());
    if (rc.clip.empty()) return status::ok;
    const clip_planes planes = view_volume_planes(vp, g);

    if (cache != nullptr)
        for (std::uint32_t i = 0; i < m.vertex_count; ++i) cache[i] = vertex(i);

    clip_vertex<NV> poly[max_clip_capacity]{};
    for (std::uint32_t t = 0; t < m.triangle_count; ++t) {
        const std::uint16_t* idx = m.indices + 3 * static_cast<std::size_t>(t);
        clip_vertex<NV> tri[3];
        for (int k = 0; k < 3; ++k) tri[k] = cache != nullptr ? cache[idx[k]] : vertex(std::uint32_t(idx[k]));
        const unsigned c0 = outcode(planes, tri[0].pos), c1 = outcode(planes, tri[1].pos),
                       c2 = outcode(planes, tri[2].pos);
        if ((c0 & c1 & c2) != 0) continue;
        if (!triangle(std::uint32_t(idx[0]), std::uint32_t(idx[1]), std::uint32_t(idx[2]),
                      static_cast<const clip_vertex<NV>*>(tri)))
            continue;
        int n = 3;
        if ((c0 | c1 | c2) != 0) {
            n = clip_triangle(tri[0], tri[1], tri[2], planes, c0 | c1 | c2, poly);
        } else {
            poly[0] = tri[0];
            poly[1] = tri[1];
            poly[2] = tri[2];
        }
        if (n < 3) continue;
        s = geo::draw_polygon(poly, n, vp, rc, span);
        if (s != status::ok) return s;
    }
    return status::ok;
}

} // namespace q3d
