// q3d/geometry/pipeline.hpp - the mesh draw loop: vertex stage, clip, project, cull, rasterize.
//
//   status s = q3d::draw_indexed<NV>(mesh, cfg, vertex, triangle, span, memory);
//
// memory picks how much of the geometry is done once (all three give bit-identical images):
//   clip_vertex<NV>* cache (or none)   vertex() per corner, or once per vertex into the cache; outcode
//                                      and projection per corner (today's loop);
//   frame_vertex<NV>* vertices         geometry once per vertex (frame_vertex.hpp): vertex(), outcode
//                                      and projection per vertex; a triangle no plane cuts is culled on
//                                      the cached screen positions and rasterized without a division;
//   band_frame<NV>* bands              the same, once per banded frame, and each band draws only the
//                                      triangles binned to the bands it can reach (band_frame.hpp).
// (A literal nullptr is ambiguous between them: leave the argument out, or cast.)
//
// Hooks (any callables; the shading code supplies them):
//   vertex(std::uint32_t i) -> clip_vertex<NV>
//       Clip-space position (typically transform_vertex(xf.mvp, mesh, i), see transform.hpp) and the NV
//       varyings of vertex i (|v| <= 32767: a view-space normal component, an intensity, ...).
//   triangle(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, const clip_vertex<NV>* v) -> bool
//       Once per triangle that is not trivially outside the view volume (all three vertices outside one
//       plane), before clipping and culling; v[0..3) are its three vertices. Per-triangle setup (a flat
//       colour, the adaptive segment size k) goes here; returning false skips the triangle. With
//       frame_vertex / band_frame memory a triangle no plane cuts is culled first (the hook is not
//       called for what is not drawn), and in bands the hook runs once per band the triangle reaches.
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
// vertex() runs for every triangle corner: 3 * triangle_count calls, about 6x the work on a closed mesh
// (T ~ 2V), but no RAM. frame_vertex memory costs 28 + 4*NV bytes a vertex (rounded up to 4) and also
// saves every per-corner outcode and projection; RAM per option: docs/performance.md ("Vertex memory and bands").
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
// Measured (x86-64, callgrind): bench_sim's firmware frame and bench_geometry, docs/performance.md.
#pragma once
#include <cstdint>

#include "q3d/geometry/band_frame.hpp"
#include "q3d/geometry/clip.hpp"
#include "q3d/geometry/frame_vertex.hpp"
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

namespace geo {

// The per-draw state: the checked viewport and guard band, the clip rectangle, the planes.
struct draw_setup {
    vertex_stage vs;
    raster_config rc;
    clip_planes planes;
};

// Validation and per-draw constants. `empty` is set when the clip rectangle misses the viewport.
// validate: false only where the same mesh's indices were validated earlier in the frame (bands).
[[nodiscard]] inline status make_draw_setup(const mesh& m, const draw_config& cfg, draw_setup& out, bool& empty,
                                            bool validate = true) {
    status s = validate ? validate_indices(m) : status::ok;
    if (s != status::ok) return s;
    out.vs.vp = viewport{cfg.viewport_x, cfg.viewport_y, cfg.width, cfg.height};
    out.vs.sub_bits = cfg.raster.sub_bits;
    s = make_guard_band(cfg.raster.sub_bits, out.vs.vp, out.vs.guard);
    if (s != status::ok) return s;
    out.vs.proj = make_projection32(out.vs.vp, out.vs.sub_bits);
    out.rc = cfg.raster;
    out.rc.clip = intersect(out.rc.clip, out.vs.vp.bounds());
    out.planes = view_volume_planes(out.vs.vp, out.vs.guard);
    empty = out.rc.clip.empty();
    return status::ok;
}

// Steps 2-5 for a triangle from its clip vertices tri[0..3) and their outcodes.
template <int NV, class TriangleFn, class SpanFn>
[[nodiscard]] status draw_clip_triangle(const std::uint16_t* idx, const clip_vertex<NV>* tri, const unsigned* code,
                                        const draw_setup& ds, TriangleFn& triangle, SpanFn& span) {
    if ((code[0] & code[1] & code[2]) != 0) return status::ok;
    if (!triangle(std::uint32_t(idx[0]), std::uint32_t(idx[1]), std::uint32_t(idx[2]), tri)) return status::ok;
    const unsigned cut = code[0] | code[1] | code[2];
    if (cut == 0) return draw_polygon(tri, 3, ds.vs.vp, ds.rc, span);
    clip_vertex<NV> poly[max_clip_capacity]{};
    const int n = clip_triangle(tri[0], tri[1], tri[2], ds.planes, cut, poly);
    return n < 3 ? status::ok : draw_polygon(poly, n, ds.vs.vp, ds.rc, span);
}

// Steps 2-5 for a triangle of prepared vertices. No plane cuts it: cull on the cached screen positions
// first (the same area, so the same decision, as draw_polygon's), then the hook, then the rasterizer;
// no division. Otherwise the clip path above, from the cached clip vertices and codes.
// Deferred varyings (frame_vertex.hpp) are computed here, after the reject or the cull.
template <int NV, class VertexFn, class TriangleFn, class SpanFn>
[[nodiscard]] status draw_frame_triangle(const std::uint16_t* idx, frame_vertex<NV>* fv, const draw_setup& ds,
                                         VertexFn& vertex, TriangleFn& triangle, SpanFn& span) {
    const frame_vertex<NV>&a = fv[idx[0]], &b = fv[idx[1]], &c = fv[idx[2]];
    if (((a.code | b.code | c.code) & code_planes) != 0) {
        if ((a.code & b.code & c.code & code_planes) != 0) return status::ok;  // outside one plane
        need_varyings(idx, vertex, fv);
        const clip_vertex<NV> tri[3] = {a.clip, b.clip, c.clip};
        const unsigned code[3] = {a.code & 0x3Fu, b.code & 0x3Fu, c.code & 0x3Fu};  // code_planes
        return draw_clip_triangle(idx, tri, code, ds, triangle, span);
    }
    if ((a.code | b.code | c.code) != 0) return status::ok;  // a vertex at W = 0: not drawn
    bool front = false;
    if (!faces_drawn(a, b, c, ds.rc.cull, front)) return status::ok;
    need_varyings(idx, vertex, fv);
    const clip_vertex<NV> tri[3] = {a.clip, b.clip, c.clip};  // the hook's view (copied after the cull)
    if (!triangle(std::uint32_t(idx[0]), std::uint32_t(idx[1]), std::uint32_t(idx[2]), tri)) return status::ok;
    raster_config fan = ds.rc;
    fan.cull = front ? cull_mode::back : cull_mode::front;
    return rasterize_triangle(screen_of(a), screen_of(b), screen_of(c), fan, span);
}

} // namespace geo

// Today's loop: the vertex hook per corner, or through a clip_vertex cache.
template <int NV, class VertexFn, class TriangleFn, class SpanFn>
[[nodiscard]] status draw_indexed(const mesh& m, const draw_config& cfg, VertexFn&& vertex, TriangleFn&& triangle,
                                  SpanFn&& span, clip_vertex<NV>* cache = nullptr) {
    geo::draw_setup ds{};
    bool empty = false;
    const status s = geo::make_draw_setup(m, cfg, ds, empty);
    if (s != status::ok || empty) return s;
    if (cache != nullptr)
        for (std::uint32_t i = 0; i < m.vertex_count; ++i) cache[i] = vertex(i);
    for (std::uint32_t t = 0; t < m.triangle_count; ++t) {
        const std::uint16_t* idx = m.indices + 3 * static_cast<std::size_t>(t);
        clip_vertex<NV> tri[3];
        unsigned code[3];
        for (int k = 0; k < 3; ++k) {
            tri[k] = cache != nullptr ? cache[idx[k]] : vertex(std::uint32_t(idx[k]));
            code[k] = view_outcode(ds.vs.vp, ds.vs.guard, tri[k].pos);
        }
        const status st = geo::draw_clip_triangle(idx, static_cast<const clip_vertex<NV>*>(tri), code, ds, triangle, span);
        if (st != status::ok) return st;
    }
    return status::ok;
}

// Geometry once per vertex: the vertex stage, outcodes and projections into `vertices` (frame_vertex.hpp,
// m.vertex_count entries), then every triangle from them. nullptr: the loop above without a cache.
template <int NV, class VertexFn, class TriangleFn, class SpanFn>
[[nodiscard]] status draw_indexed(const mesh& m, const draw_config& cfg, VertexFn&& vertex, TriangleFn&& triangle,
                                  SpanFn&& span, frame_vertex<NV>* vertices) {
    if (vertices == nullptr) return draw_indexed<NV>(m, cfg, vertex, triangle, span, static_cast<clip_vertex<NV>*>(nullptr));
    geo::draw_setup ds{};
    bool empty = false;
    const status s = geo::make_draw_setup(m, cfg, ds, empty);
    if (s != status::ok || empty) return s;
    prepare_vertices(m, ds.vs, vertex, vertices);
    for (std::uint32_t t = 0; t < m.triangle_count; ++t) {
        const status st =
            geo::draw_frame_triangle(m.indices + 3 * static_cast<std::size_t>(t), vertices, ds, vertex, triangle, span);
        if (st != status::ok) return st;
    }
    return status::ok;
}

// One band of a banded frame (band_frame.hpp): the vertex pass and the binning on the frame's first
// band, then only this band's triangles. cfg.raster.clip is the band. Without bins, the frame_vertex
// loop above; without vertices (or bf == nullptr), the loop without a cache.
template <int NV, class VertexFn, class TriangleFn, class SpanFn>
[[nodiscard]] status draw_indexed(const mesh& m, const draw_config& cfg, VertexFn&& vertex, TriangleFn&& triangle,
                                  SpanFn&& span, band_frame<NV>* bf) {
    if (bf == nullptr || bf->vertices == nullptr)
        return draw_indexed<NV>(m, cfg, vertex, triangle, span, static_cast<clip_vertex<NV>*>(nullptr));
    if (bf->bins == nullptr) return draw_indexed<NV>(m, cfg, vertex, triangle, span, bf->vertices);
    if (bf->band_lines <= 0 || bf->bands <= 0 || m.triangle_count > 65535u) return status::bad_argument;
    if (std::int64_t(bf->bands) * bf->band_lines < std::int64_t(cfg.viewport_y) + cfg.height) return status::bad_argument;
    if (bf->bin_entries < band_bin_entries(m.triangle_count, bf->bands)) return status::buffer_too_small;
    const int y0 = cfg.raster.clip.y0 > 0 ? cfg.raster.clip.y0 : 0;
    const int band = y0 / bf->band_lines;
    const bool same_mesh = bf->mesh_indices == m.indices && bf->mesh_positions == m.positions &&
                           bf->mesh_normals == m.normals && bf->mesh_vertices == m.vertex_count &&
                           bf->mesh_triangles == m.triangle_count;
    const bool new_frame = bf->last_band < 0 || band <= bf->last_band || !same_mesh;
    geo::draw_setup ds{};
    bool empty = false;
    status s = geo::make_draw_setup(m, cfg, ds, empty, new_frame);
    if (s != status::ok || empty) {
        if (new_frame) bf->last_band = -1;  // nothing prepared: the next band starts the frame
        return s;
    }
    const geo::bin_lists bl = geo::bin_layout(bf->bins, m.triangle_count, bf->bands);
    if (new_frame) {
        prepare_vertices(m, ds.vs, vertex, bf->vertices);
        geo::bin_triangles(m, bf->vertices, ds.rc.cull, ds.vs.sub_bits, bf->band_lines, bf->bands, bl);
        bf->mesh_indices = m.indices;
        bf->mesh_positions = m.positions;
        bf->mesh_normals = m.normals;
        bf->mesh_vertices = m.vertex_count;
        bf->mesh_triangles = m.triangle_count;
    }
    bf->last_band = band;
    return geo::walk_band(m, bf->vertices, ds.vs.sub_bits, bf->band_lines, bf->bands, bl, ds.rc.clip.y0,
                          ds.rc.clip.y1, [&](const std::uint16_t* idx) {
                              return geo::draw_frame_triangle(idx, bf->vertices, ds, vertex, triangle, span);
                          });
}

} // namespace q3d
