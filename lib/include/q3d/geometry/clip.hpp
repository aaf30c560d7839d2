// q3d/geometry/clip.hpp - homogeneous clipping of triangles (Sutherland-Hodgman on a stack polygon).
//
// A plane is an integer linear form on the raw clip-space position: a vertex p is inside when
//     dist(p) = a*x + b*y + c*z + d*w >= 0      (raw q16_16 values, summed exactly in 64 bits)
// The pipeline clips against near (z >= 0), far (z <= w) and the four guard-band planes
// (width*|x| <= kx*w, height*|y| <= ky*w, see viewport.hpp), so a triangle with vertices behind the
// camera is cut at the near plane, never dropped or wrapped, and nothing reaching the rasterizer leaves
// its coordinate range.
//
// New vertices. An edge crossing a plane is always cut from its inside end I towards its outside end O,
// so the two triangles sharing an edge produce the same new vertex (no cracks):
//     t = dI / (dI - dO)  in [0, 1), as a 30-bit fraction: both distances are shifted right together
//         until dI - dO < 2^32 (so t keeps >= 31 significant bits), then t = round(dI * 2^30 / (dI - dO)).
//     new = I + round((O - I) * t / 2^30)   for the position and every varying (64-bit products).
// Error: |t - t_exact| <= 2^-30 (+ the shift's relative 2^-31), so each new coordinate (and varying)
// is within 0.5 LSB + |O - I| * 2^-29 of the exact intersection. Measured (tests/geometry/test_clip.cpp,
// 10^5 seeded random edges per class): worst 0.5 LSB on edges shorter than 2^20 raw (16 units), 2.1 LSB
// on edges up to 2^32 raw (the whole q16_16 range).
// A new vertex may therefore lie a few LSB outside the plane it was cut at: the rasterizer accepts one
// pixel beyond its guard band for that, project_vertex clamps to it, and depth saturates, so it never
// matters.
//
// Cost: per-triangle work (64-bit multiply and one 64-bit division per new vertex), never per pixel.
// Stack: two polygons of max_clip_capacity vertices (2 * 12 * (16 + 4 NV) bytes; 1152 bytes at NV = 8).
#pragma once
#include <cstdint>

#include "q3d/geometry/vertex.hpp"
#include "q3d/geometry/wide.hpp"

namespace q3d {

struct clip_plane {
    std::int32_t a = 0, b = 0, c = 0, d = 0;
};

inline constexpr int max_clip_planes = 6;
// A convex triangle gains at most one vertex per plane: 3 + 6.
inline constexpr int max_clip_vertices = 3 + max_clip_planes;
// Buffer size with headroom: rounding can make a polygon of near-zero area very slightly non-convex;
// should it ever still outgrow this, the polygon is dropped (it covers no pixel centre then).
inline constexpr int max_clip_capacity = max_clip_vertices + 3;

struct clip_planes {
    clip_plane plane[max_clip_planes];
    int count = 0;
};

// Exact signed distance (scaled by the plane's coefficients). |a..d| < 2^16 and |raw| <= 2^31 give
// |result| < 2^50.
[[nodiscard]] constexpr std::int64_t plane_distance(const clip_plane& p, const vec4_16& v) {
    return std::int64_t(p.a) * v.x.raw() + std::int64_t(p.b) * v.y.raw() + std::int64_t(p.c) * v.z.raw() +
           std::int64_t(p.d) * v.w.raw();
}

// Bit i set when v is outside plane i.
[[nodiscard]] constexpr unsigned outcode(const clip_planes& planes, const vec4_16& v) {
    unsigned code = 0;
    for (int i = 0; i < planes.count; ++i)
        if (plane_distance(planes.plane[i], v) < 0) code |= 1u << i;
    return code;
}

namespace geo {

// a + round((b - a) * t / 2^30), 0 <= t <= 2^30; |b - a| < 2^32, so the product stays below 2^62.
[[nodiscard]] constexpr std::int32_t lerp30(std::int32_t a, std::int32_t b, std::int64_t t) {
    const std::int64_t diff = std::int64_t(b) - a;
    return sat32(std::int64_t(a) + ((diff * t + (std::int64_t(1) << 29)) >> 30));
}

template <int NV>
[[nodiscard]] constexpr clip_vertex<NV> cut_edge(const clip_vertex<NV>& in, const clip_vertex<NV>& out,
                                                 std::int64_t d_in, std::int64_t d_out) {
    std::int64_t span = d_in - d_out;  // > 0: d_in >= 0 > d_out
    const int excess = bit_length(span) - 32;
    if (excess > 0) {
        d_in >>= excess;
        span >>= excess;
        if (span == 0) span = 1;
    }
    std::int64_t t = round_half_up_div(d_in * (std::int64_t(1) << 30), span);
    if (t > (std::int64_t(1) << 30)) t = std::int64_t(1) << 30;
    if (t < 0) t = 0;
    clip_vertex<NV> r{};
    r.pos.x = q16_16::from_raw(lerp30(in.pos.x.raw(), out.pos.x.raw(), t));
    r.pos.y = q16_16::from_raw(lerp30(in.pos.y.raw(), out.pos.y.raw(), t));
    r.pos.z = q16_16::from_raw(lerp30(in.pos.z.raw(), out.pos.z.raw(), t));
    r.pos.w = q16_16::from_raw(lerp30(in.pos.w.raw(), out.pos.w.raw(), t));
    for (int k = 0; k < NV; ++k) r.v[k] = lerp30(in.v[k], out.v[k], t);
    return r;
}

// One Sutherland-Hodgman pass: src[0..n) against plane p into dst; returns the new count, or -1 when
// dst would overflow max_clip_capacity.
template <int NV>
constexpr int clip_against(const clip_plane& p, const clip_vertex<NV>* src, int n, clip_vertex<NV>* dst) {
    int m = 0;
    for (int i = 0; i < n; ++i) {
        const clip_vertex<NV>& a = src[i];
        const clip_vertex<NV>& b = src[i + 1 == n ? 0 : i + 1];
        const std::int64_t da = plane_distance(p, a.pos), db = plane_distance(p, b.pos);
        if (da >= 0) {
            if (m == max_clip_capacity) return -1;
            dst[m++] = a;
        }
        if ((da >= 0) != (db >= 0)) {
            if (m == max_clip_capacity) return -1;
            dst[m++] = da >= 0 ? cut_edge(a, b, da, db) : cut_edge(b, a, db, da);
        }
    }
    return m;
}

} // namespace geo

// Clips triangle (a, b, c) against the planes whose bits are set in `mask` (pass the OR of the three
// outcodes: planes no vertex is outside of cannot cut it). Writes the convex polygon, in the triangle's
// winding order, to out[0..n) and returns n: 0 when nothing is left, else 3..max_clip_vertices.
template <int NV>
[[nodiscard]] constexpr int clip_triangle(const clip_vertex<NV>& a, const clip_vertex<NV>& b, const clip_vertex<NV>& c,
                                          const clip_planes& planes, unsigned mask,
                                          clip_vertex<NV> (&out)[max_clip_capacity]) {
    clip_vertex<NV> tmp[max_clip_capacity]{};
    clip_vertex<NV>* src = out;
    clip_vertex<NV>* dst = tmp;
    src[0] = a;
    src[1] = b;
    src[2] = c;
    int n = 3;
    for (int i = 0; i < planes.count && n > 0; ++i) {
        if ((mask & (1u << i)) == 0) continue;
        n = geo::clip_against(planes.plane[i], src, n, dst);
        if (n < 3) n = 0;  // also -1 (overflow): a degenerate sliver
        clip_vertex<NV>* t = src;
        src = dst;
        dst = t;
    }
    if (src != out)
        for (int i = 0; i < n; ++i) out[i] = src[i];
    return n;
}

} // namespace q3d
