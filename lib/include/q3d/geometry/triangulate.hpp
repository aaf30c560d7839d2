// q3d/geometry/triangulate.hpp - a projected clipped polygon into triangles that never overlap.
//
// A clipped triangle is convex in clip space, but rounding its vertices to the subpixel grid can make
// a long, thin polygon very slightly non-convex (almost collinear edges turning the wrong way by a
// fraction of a subpixel), or even twist it. A plain fan would then overlap itself and write pixels
// twice. So:
//   1. vertices that repeat their predecessor or make no turn (collinear, or a zero-area spike) are
//      dropped: that changes no covered point;
//   2. a polygon whose every turn agrees with its orientation is convex: fan from vertex 0 (the common
//      case, n turn tests);
//   3. otherwise ear clipping (an ear: a vertex turning the polygon's way with no other vertex inside
//      or on its triangle) splits the exact rounded polygon, so its edges, and with them the edges
//      shared with neighbouring triangles, stay exactly as they are: no crack, no overlap. It is
//      accepted only when every triangle has the polygon's orientation (then the triangles' winding
//      numbers are 0 or 1 everywhere: nothing is covered twice);
//   4. else (the rounded polygon twisted itself: a sliver thinner than a subpixel next to a vertex
//      made by clipping) its convex hull is fanned: a superset, so never a gap, but it may reach into
//      a neighbour by a sub-subpixel sliver.
// Known limit: a vertex made by clipping is rounded on its own, so next to a clipped vertex whose
// polygon angle is below a subpixel's worth, a rounded polygon can turn reflex there and overlap its
// neighbour in a sliver narrower than a subpixel. Measured (tests/geometry/test_watertight.cpp, 60
// random far-clipped grids a run): 0 to 2 pixel centres written twice per ~120,000 covered, never a
// crack; grids clipped only at the near plane and the guard band: none. Unclipped triangles keep the
// rasterizer's exact watertightness.
// Every emitted triangle has the polygon's orientation.
// Cost: per-triangle work with 64-bit products; steps 3-4 run only for rounding-bent slivers.
#pragma once
#include <cstdint>

#include "q3d/geometry/clip.hpp"
#include "q3d/raster/rasterize.hpp"
#include "q3d/raster/span.hpp"
#include "q3d/status.hpp"

namespace q3d::geo {

template <int NV>
[[nodiscard]] constexpr std::int64_t turn(const screen_vertex<NV>& a, const screen_vertex<NV>& b,
                                          const screen_vertex<NV>& c) {
    return triangle_area2(a, b, c);
}

// Removes repeated and collinear vertices from ring idx[0..n) in place; returns the new count.
template <int NV>
constexpr int drop_flat_vertices(const screen_vertex<NV>* v, int* idx, int n) {
    bool changed = true;
    while (changed && n >= 3) {
        changed = false;
        for (int i = 0; i < n && n >= 3; ++i) {
            const int p = idx[(i + n - 1) % n], c = idx[i], q = idx[(i + 1) % n];
            if (turn(v[p], v[c], v[q]) != 0) continue;
            for (int k = i; k + 1 < n; ++k) idx[k] = idx[k + 1];
            --n;
            changed = true;
        }
    }
    return n;
}

// Is p inside or on triangle (a, b, c) of orientation sign s (+1 or -1)?
template <int NV>
[[nodiscard]] constexpr bool inside_or_on(const screen_vertex<NV>& a, const screen_vertex<NV>& b,
                                          const screen_vertex<NV>& c, const screen_vertex<NV>& p, int s) {
    return s * turn(a, b, p) >= 0 && s * turn(b, c, p) >= 0 && s * turn(c, a, p) >= 0;
}

// Ear clipping of ring idx[0..n) with orientation s into tri[] (3 indices each). Returns the number of
// triangles, or -1 when some step finds no ear or the last triangle turns the wrong way.
template <int NV>
constexpr int clip_ears(const screen_vertex<NV>* v, int* idx, int n, int s, int* tri) {
    int count = 0;
    while (n > 3) {
        int ear = -1;
        for (int i = 0; i < n && ear < 0; ++i) {
            const int p = idx[(i + n - 1) % n], c = idx[i], q = idx[(i + 1) % n];
            if (s * turn(v[p], v[c], v[q]) <= 0) continue;
            bool empty = true;
            for (int k = 0; k < n && empty; ++k) {
                const int o = idx[k];
                if (o != p && o != c && o != q) empty = !inside_or_on(v[p], v[c], v[q], v[o], s);
            }
            if (empty) ear = i;
        }
        if (ear < 0) return -1;
        tri[3 * count] = idx[(ear + n - 1) % n];
        tri[3 * count + 1] = idx[ear];
        tri[3 * count + 2] = idx[(ear + 1) % n];
        ++count;
        for (int k = ear; k + 1 < n; ++k) idx[k] = idx[k + 1];
        --n;
    }
    if (s * turn(v[idx[0]], v[idx[1]], v[idx[2]]) <= 0) return -1;
    tri[3 * count] = idx[0];
    tri[3 * count + 1] = idx[1];
    tri[3 * count + 2] = idx[2];
    return count + 1;
}

// The convex hull of the points idx[0..n) (gift wrapping, n <= max_clip_capacity), written back into
// idx with orientation s; returns its vertex count.
template <int NV>
constexpr int convex_hull(const screen_vertex<NV>* v, int* idx, int n, int s) {
    int pts[max_clip_capacity]{};
    for (int i = 0; i < n; ++i) pts[i] = idx[i];
    auto dist2 = [&](int a, int b) {
        const std::int64_t dx = std::int64_t(v[pts[b]].x) - v[pts[a]].x, dy = std::int64_t(v[pts[b]].y) - v[pts[a]].y;
        return dx * dx + dy * dy;
    };
    int start = 0;  // the lowest x (then y): certainly on the hull
    for (int i = 1; i < n; ++i)
        if (v[pts[i]].x < v[pts[start]].x || (v[pts[i]].x == v[pts[start]].x && v[pts[i]].y < v[pts[start]].y)) start = i;
    int m = 0, cur = start;
    do {
        idx[m++] = pts[cur];
        int next = cur == 0 ? 1 : 0;
        for (int i = 0; i < n; ++i) {
            if (i == cur) continue;
            const std::int64_t t = s * turn(v[pts[cur]], v[pts[next]], v[pts[i]]);
            // i outside cur->next is further out; on the line, the farther point is the hull's corner.
            if (t < 0 || (t == 0 && dist2(cur, i) > dist2(cur, next))) next = i;
        }
        cur = next;
    } while (cur != start && m < n);
    return m;
}

// Calls emit(a, b, c) -> status for each triangle of ring idx[0..n) (n >= 3, flat vertices already
// dropped) of orientation s (+1 or -1). Stops at and returns the first status other than ok.
template <int NV, class EmitFn>
[[nodiscard]] constexpr status triangulate(const screen_vertex<NV>* v, int* idx, int n, int s, EmitFn&& emit) {
    bool convex = true;
    for (int i = 0; i < n && convex && n > 3; ++i)
        convex = s * turn(v[idx[(i + n - 1) % n]], v[idx[i]], v[idx[(i + 1) % n]]) > 0;
    if (!convex) {
        int ring[max_clip_capacity]{};
        for (int i = 0; i < n; ++i) ring[i] = idx[i];
        int tri[3 * max_clip_capacity]{};
        const int count = clip_ears(v, ring, n, s, tri);
        for (int t = 0; t < count; ++t) {
            const status st = emit(v[tri[3 * t]], v[tri[3 * t + 1]], v[tri[3 * t + 2]]);
            if (st != status::ok) return st;
        }
        if (count > 0) return status::ok;
        n = convex_hull(v, idx, n, s);
    }
    for (int i = 1; i + 1 < n; ++i) {
        const status st = emit(v[idx[0]], v[idx[i]], v[idx[i + 1]]);
        if (st != status::ok) return st;
    }
    return status::ok;
}

} // namespace q3d::geo
