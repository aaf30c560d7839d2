// q3d/geometry/band_frame.hpp - caller-owned memory that makes a banded frame cost about one frame.
//
// Without it every band re-runs the whole draw: the vertex stage and every triangle's outcodes,
// projection, cull and bounding-box reject, once per band. With a band_frame passed to draw_indexed
// (pipeline.hpp) or a shade::draw_* call, the first band of a frame
//   1. runs the vertex stage once per vertex into `vertices` (frame_vertex.hpp), and
//   2. bins every triangle that can be drawn (not trivially outside, not culled, not above row 0)
//      into the list of the first band it can touch: floor(min y / 2^sub_bits) / band_lines, a
//      conservative bound (no covered pixel centre lies above it). Triangles a plane cuts go to one
//      extra list that every band walks (their extent is only known after clipping).
// Each band then draws only the triangles of the lists it can reach, in mesh order (a merge of the
// lists, each kept in mesh order), skipping those whose last row lies above the band: the output is
// bit-identical to the full frame for every band_lines (tests/geometry/test_band_frame.cpp).
// A new frame starts when a draw's band (its clip rectangle's first row / band_lines) is not after the
// band drawn last, so render_bands' order (0, 1, 2, ...) needs no reset. Change nothing between the
// bands of one frame (mesh, matrices, viewport, sub_bits, cull mode, and the lighting, material and
// specular table: deferred varyings (frame_vertex.hpp) are computed by whichever band first draws a
// triangle through the vertex). Another mesh (indices, positions, normals or counts) starts a new
// frame.
//
// Lists: `bins` holds band_bin_entries(triangle_count, bands) uint16: a next-triangle link per
// triangle, then head, tail, cursor and last-row per list (bands + 1 lists). Limits: triangle_count
// <= 65535 (links are uint16), bands >= 1 and bands * band_lines at least the viewport's last row
// (viewport_y + height: a triangle binned past the last list would be dropped), otherwise the draw
// returns status::bad_argument; bin_entries below band_bin_entries: status::buffer_too_small.
// RAM, 240x240 in 8-line bands (30 bands), bunny (1,839 vertices, 3,674 triangles) at NV = 3:
// 73,560 bytes of vertices + 7,596 bytes of lists (docs/performance.md has the table).
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/geometry/frame_vertex.hpp"
#include "q3d/raster/rasterize.hpp"

namespace q3d {

template <int NV>
struct band_frame {
    frame_vertex<NV>* vertices = nullptr;  // mesh.vertex_count entries
    std::uint16_t* bins = nullptr;         // band_bin_entries(mesh.triangle_count, bands) entries
    int band_lines = 0;                    // rows per band (render_bands' band_lines)
    int bands = 0;                         // bands per frame: ceil(frame height / band_lines)
    std::size_t bin_entries = 0;           // entries `bins` holds (the draw checks them)
    int last_band = -1;                    // set by the draw: the band drawn last (-1: none yet)
    // Set by the draw at a frame's first band: the mesh its indices were validated for. A later band
    // of the same mesh skips validate_indices (a pass over every index, ~90 k Cortex-M0 instructions
    // for the bunny: per band it was a third of the 8-line bands' overhead); another mesh starts a
    // new frame (vertex pass, binning, validation).
    // The triangles a later band walks still have their indices checked (three compares each), so
    // indices changed in place between bands cannot reach outside `vertices`.
    const std::uint16_t* mesh_indices = nullptr;
    const std::int16_t* mesh_positions = nullptr;
    const std::int16_t* mesh_normals = nullptr;
    std::uint32_t mesh_vertices = 0, mesh_triangles = 0;
};

[[nodiscard]] constexpr std::size_t band_bin_entries(std::uint32_t triangle_count, int bands) {
    return std::size_t(triangle_count) + 4 * (std::size_t(bands > 0 ? bands : 0) + 1);
}

namespace geo {

inline constexpr std::uint16_t bin_end = 0xFFFF;

// The lists inside band_frame::bins; list `bands` holds the triangles a plane cuts.
struct bin_lists {
    std::uint16_t* next;    // [triangle_count] the next triangle of the same list
    std::uint16_t* head;    // [lists]
    std::uint16_t* tail;    // [lists]
    std::uint16_t* cursor;  // [lists] scratch of the band walk
    std::uint16_t* reach;   // [lists] the last row any of its triangles can touch
    int lists;
};

[[nodiscard]] inline bin_lists bin_layout(std::uint16_t* bins, std::uint32_t triangle_count, int bands) {
    const std::size_t lists = std::size_t(bands) + 1;
    std::uint16_t* p = bins + triangle_count;
    return {bins, p, p + lists, p + 2 * lists, p + 3 * lists, bands + 1};
}

// floor(y / 2^sub_bits): the row of a subpixel coordinate (arithmetic shift of a negative value).
[[nodiscard]] constexpr std::int32_t row_of(std::int32_t y, int sub_bits) {
    return y >= 0 ? y >> sub_bits : -((-y - 1) >> sub_bits) - 1;
}

// The sign of triangle_area2 (raster/rasterize.hpp) of three projected positions. Their differences
// fit int32 (|x|, |y| <= max_vertex_raw < 2^18); when all four lie in [-2^15, 2^15) each product is
// within [-(2^30 - 2^15), 2^30] and their difference within +-(2^31 - 2^15): exact in int32 (on a
// Cortex-M0 two MULS instead of two __aeabi_lmul calls; every triangle up to 2048 pixels across at
// sub_bits 4). Larger ones take the 64-bit products. Exact either way.
[[nodiscard]] constexpr int area2_sign(std::int32_t ax, std::int32_t ay, std::int32_t bx, std::int32_t by,
                                       std::int32_t cx, std::int32_t cy) {
    const std::int32_t ux = bx - ax, uy = by - ay, vx = cx - ax, vy = cy - ay;
    const auto biased = [](std::int32_t v) { return static_cast<std::uint32_t>(v) + 32768u; };
    if ((biased(ux) | biased(uy) | biased(vx) | biased(vy)) < 65536u) {
        const std::int32_t a = ux * vy - uy * vx;
        return a < 0 ? -1 : (a > 0 ? 1 : 0);
    }
    const std::int64_t a = std::int64_t(ux) * vy - std::int64_t(uy) * vx;
    return a < 0 ? -1 : (a > 0 ? 1 : 0);
}

// Whether a triangle of three projected (code 0) vertices survives the cull of draw_frame_triangle:
// the sign of its triangle_area2, as draw_polygon decides it.
template <int NV>
[[nodiscard]] constexpr bool faces_drawn(const frame_vertex<NV>& a, const frame_vertex<NV>& b,
                                         const frame_vertex<NV>& c, cull_mode cull, bool& front) {
    const int sign = area2_sign(a.x, a.y, b.x, b.y, c.x, c.y);
    front = sign < 0;
    return sign != 0 && !(cull == cull_mode::back && !front) && !(cull == cull_mode::front && front);
}

// The rows [first, last] a triangle of three code-0 vertices can cover (conservative).
template <int NV>
constexpr void triangle_rows(const frame_vertex<NV>& a, const frame_vertex<NV>& b, const frame_vertex<NV>& c,
                             int sub_bits, std::int32_t& first, std::int32_t& last) {
    const std::int32_t lo = a.y < b.y ? (a.y < c.y ? a.y : c.y) : (b.y < c.y ? b.y : c.y);
    const std::int32_t hi = a.y > b.y ? (a.y > c.y ? a.y : c.y) : (b.y > c.y ? b.y : c.y);
    first = row_of(lo, sub_bits);
    last = row_of(hi, sub_bits);
}

// Step 2 above: every drawable triangle of m into the list of the first band it can touch.
template <int NV>
void bin_triangles(const mesh& m, const frame_vertex<NV>* fv, cull_mode cull, int sub_bits, int band_lines,
                   int bands, const bin_lists& bl) {
    for (int j = 0; j < bl.lists; ++j) {
        bl.head[j] = bl.tail[j] = bin_end;
        bl.reach[j] = 0;
    }
    for (std::uint32_t t = 0; t < m.triangle_count; ++t) {
        const std::uint16_t* idx = m.indices + 3 * static_cast<std::size_t>(t);
        const frame_vertex<NV>&a = fv[idx[0]], &b = fv[idx[1]], &c = fv[idx[2]];
        if ((a.code & b.code & c.code & code_planes) != 0) continue;
        int list = bands;
        std::int32_t last = 0xFFFE;
        if (((a.code | b.code | c.code) & code_planes) == 0) {
            bool front = false;
            if ((a.code | b.code | c.code) != 0 || !faces_drawn(a, b, c, cull, front))
                continue;
            std::int32_t first = 0;
            triangle_rows(a, b, c, sub_bits, first, last);
            if (last < 0) continue;
            list = first < 0 ? 0 : first / band_lines;
            if (list >= bands) continue;
            if (last > 0xFFFE) last = 0xFFFE;
        }
        bl.next[t] = bin_end;
        if (bl.head[list] == bin_end) bl.head[list] = static_cast<std::uint16_t>(t);
        else bl.next[bl.tail[list]] = static_cast<std::uint16_t>(t);
        bl.tail[list] = static_cast<std::uint16_t>(t);
        if (last > bl.reach[list]) bl.reach[list] = static_cast<std::uint16_t>(last);
    }
}

// Calls draw(t) -> status for the triangles of the lists that can reach rows [y0, y1), in mesh order,
// skipping those (of code-0 vertices) whose rows end above y0.
template <int NV, class DrawFn>
[[nodiscard]] status walk_band(const mesh& m, const frame_vertex<NV>* fv, int sub_bits, int band_lines, int bands,
                               const bin_lists& bl, int y0, int y1, DrawFn&& draw) {
    int k = 0;
    const int last_list = (y1 - 1) / band_lines < bands ? (y1 - 1) / band_lines : bands - 1;
    for (int j = 0; j <= last_list; ++j)
        if (bl.head[j] != bin_end && bl.reach[j] >= y0) bl.cursor[k++] = bl.head[j];
    if (bl.head[bands] != bin_end) bl.cursor[k++] = bl.head[bands];
    while (k > 0) {
        int pick = 0;  // the list whose next triangle comes first in the mesh
        for (int i = 1; i < k; ++i)
            if (bl.cursor[i] < bl.cursor[pick]) pick = i;
        const std::uint16_t t = bl.cursor[pick];
        bl.cursor[pick] = bl.next[t];
        if (bl.cursor[pick] == bin_end) bl.cursor[pick] = bl.cursor[--k];
        const std::uint16_t* idx = m.indices + 3 * static_cast<std::size_t>(t);
        if (idx[0] >= m.vertex_count || idx[1] >= m.vertex_count || idx[2] >= m.vertex_count)
            return status::bad_argument;  // changed since the frame's validation (band_frame.hpp)
        const frame_vertex<NV>&a = fv[idx[0]], &b = fv[idx[1]], &c = fv[idx[2]];
        if (((a.code | b.code | c.code) & code_planes) == 0) {
            std::int32_t first = 0, last = 0;
            triangle_rows(a, b, c, sub_bits, first, last);
            if (last < y0 || first >= y1) continue;
        }
        const status s = draw(idx);
        if (s != status::ok) return s;
    }
    return status::ok;
}

} // namespace geo
} // namespace q3d
