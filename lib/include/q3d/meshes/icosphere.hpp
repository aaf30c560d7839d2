// q3d/meshes/icosphere.hpp - a geodesic sphere generated into caller-owned arrays.
//
//   constexpr int f = 4;                                       // 162 vertices, 320 triangles
//   static std::int16_t pos[3 * icosphere_vertex_count(f)], nrm[3 * icosphere_vertex_count(f)];
//   static std::uint16_t idx[3 * icosphere_triangle_count(f)];
//   mesh m;  status s = make_icosphere(f, pos, nrm, idx, icosphere_vertex_count(f),
//                                      icosphere_triangle_count(f), m);
//
// Each of the icosahedron's 20 faces is cut into frequency^2 triangles and every grid point pushed
// out to the unit sphere (raw 16384 in q2_14, scale 1). Vertices are shared (10 f^2 + 2 of them, no
// duplicates along the icosahedron's edges), triangles wind counter-clockwise seen from outside, and
// the normals are the unit positions themselves. Frequencies 1, 2, 4, 8 give the subdivision levels
// 0..3 of the usual midpoint icosphere (the same vertex count; points spaced evenly along each edge).
// Format and rounding: a grid point is the weighted sum of its face's corners (exact, 64-bit) and each
// component of its unit vector is rounded to nearest; measured |p| within 1 LSB of 16384
// (tests/scene/test_meshes.cpp, every vertex of frequencies 1..16). Integer only; deterministic.
// status::bad_argument for a frequency outside 1..icosphere_max_frequency or a null array (normals
// may be nullptr: the mesh then has none); buffer_too_small when a capacity (in vertices and in
// triangles) is below the counts. Nothing is written on failure. Cost: setup (64-bit square roots).
#pragma once
#include <cstdint>

#include "q3d/math/isqrt.hpp"
#include "q3d/mesh.hpp"
#include "q3d/status.hpp"

namespace q3d::meshes {

inline constexpr int icosphere_max_frequency = 80;  // 64002 vertices: the 16-bit index limit

[[nodiscard]] constexpr std::uint32_t icosphere_vertex_count(int frequency) {
    return 10u * std::uint32_t(frequency) * std::uint32_t(frequency) + 2u;
}
[[nodiscard]] constexpr std::uint32_t icosphere_triangle_count(int frequency) {
    return 20u * std::uint32_t(frequency) * std::uint32_t(frequency);
}

namespace detail {

// The icosahedron: corners (0, +-1, +-phi) and their cyclic permutations (phi ~ 26510 / 16384),
// faces counter-clockwise from outside.
inline constexpr std::int32_t ico_corner[12][3] = {
    {-16384, 26510, 0}, {16384, 26510, 0}, {-16384, -26510, 0}, {16384, -26510, 0},
    {0, -16384, 26510}, {0, 16384, 26510}, {0, -16384, -26510}, {0, 16384, -26510},
    {26510, 0, -16384}, {26510, 0, 16384}, {-26510, 0, -16384}, {-26510, 0, 16384}};
inline constexpr std::uint8_t ico_face[20][3] = {
    {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
    {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};

struct edge_table {
    std::uint8_t lo[30]{}, hi[30]{};
};

constexpr edge_table build_edges() {
    edge_table t{};
    int n = 0;
    for (const auto& f : ico_face)
        for (int k = 0; k < 3; ++k) {
            const int a = f[k], b = f[(k + 1) % 3], lo = a < b ? a : b, hi = a < b ? b : a;
            bool seen = false;
            for (int e = 0; e < n; ++e) seen = seen || (t.lo[e] == lo && t.hi[e] == hi);
            if (!seen) {
                t.lo[n] = static_cast<std::uint8_t>(lo);
                t.hi[n] = static_cast<std::uint8_t>(hi);
                ++n;
            }
        }
    return t;
}
inline constexpr edge_table ico_edges = build_edges();

constexpr int edge_of(int a, int b) {
    const int lo = a < b ? a : b, hi = a < b ? b : a;
    for (int e = 0; e < 30; ++e)
        if (ico_edges.lo[e] == lo && ico_edges.hi[e] == hi) return e;
    return 0;  // unreachable: every face edge is in the table
}

// Vertex numbering: 12 corners, then f - 1 points per edge (from its lower corner), then the
// (f - 1)(f - 2) / 2 interior points of each face, row by row.
struct ico_grid {
    int f;
    [[nodiscard]] constexpr std::uint32_t on_edge(int a, int b, int k) const {  // k steps from a to b
        const int from_lo = a < b ? k : f - k;
        return std::uint32_t(12 + edge_of(a, b) * (f - 1) + from_lo - 1);
    }
    // Point (i, j) of face fi: weight i on corner B, j on corner C, f - i - j on corner A.
    [[nodiscard]] constexpr std::uint32_t index(int fi, int i, int j) const {
        const int A = ico_face[fi][0], B = ico_face[fi][1], C = ico_face[fi][2];
        if (i == 0 && j == 0) return std::uint32_t(A);
        if (i == f) return std::uint32_t(B);
        if (j == f) return std::uint32_t(C);
        if (j == 0) return on_edge(A, B, i);
        if (i == 0) return on_edge(A, C, j);
        if (i + j == f) return on_edge(B, C, j);
        const int before = (j - 1) * (f - 1) - (j - 1) * j / 2;  // interior points in rows 1 .. j-1
        return std::uint32_t(12 + 30 * (f - 1) + fi * (f - 1) * (f - 2) / 2 + before + i - 1);
    }
};

// Unit vector of a non-zero integer vector (|c| < 2^22), q2_14, each component rounded to nearest.
constexpr void unit_q2_14(const std::int64_t (&v)[3], std::int16_t* out) {
    std::int64_t s[3] = {v[0] * 256, v[1] * 256, v[2] * 256};  // more bits for the square root
    const std::uint64_t len2 = std::uint64_t(s[0] * s[0]) + std::uint64_t(s[1] * s[1]) + std::uint64_t(s[2] * s[2]);
    const std::int64_t len = std::int64_t(isqrt64(len2));
    for (int c = 0; c < 3; ++c) {
        const std::int64_t n = s[c] * 16384;
        const std::int64_t r = n >= 0 ? (n + len / 2) / len : -((-n + len / 2) / len);
        out[c] = static_cast<std::int16_t>(r);
    }
}

} // namespace detail

[[nodiscard]] constexpr status make_icosphere(int frequency, std::int16_t* positions, std::int16_t* normals,
                                              std::uint16_t* indices, std::uint32_t vertex_capacity,
                                              std::uint32_t triangle_capacity, mesh& out) {
    if (frequency < 1 || frequency > icosphere_max_frequency || positions == nullptr || indices == nullptr)
        return status::bad_argument;
    const int f = frequency;
    if (vertex_capacity < icosphere_vertex_count(f) || triangle_capacity < icosphere_triangle_count(f))
        return status::buffer_too_small;
    const detail::ico_grid g{f};
    std::uint32_t t = 0;
    for (int fi = 0; fi < 20; ++fi) {
        const auto& A = detail::ico_corner[detail::ico_face[fi][0]];
        const auto& B = detail::ico_corner[detail::ico_face[fi][1]];
        const auto& C = detail::ico_corner[detail::ico_face[fi][2]];
        for (int j = 0; j <= f; ++j)
            for (int i = 0; i + j <= f; ++i) {
                // Shared points get the same exact sum from every face, so the same rounding.
                const std::int64_t p[3] = {std::int64_t(A[0]) * (f - i - j) + std::int64_t(B[0]) * i + std::int64_t(C[0]) * j,
                                           std::int64_t(A[1]) * (f - i - j) + std::int64_t(B[1]) * i + std::int64_t(C[1]) * j,
                                           std::int64_t(A[2]) * (f - i - j) + std::int64_t(B[2]) * i + std::int64_t(C[2]) * j};
                detail::unit_q2_14(p, positions + 3 * g.index(fi, i, j));
            }
        auto put = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            indices[3 * t] = static_cast<std::uint16_t>(a);
            indices[3 * t + 1] = static_cast<std::uint16_t>(b);
            indices[3 * t + 2] = static_cast<std::uint16_t>(c);
            ++t;
        };
        for (int j = 0; j < f; ++j)
            for (int i = 0; i + j < f; ++i) {
                put(g.index(fi, i, j), g.index(fi, i + 1, j), g.index(fi, i, j + 1));
                if (i + j + 1 < f) put(g.index(fi, i + 1, j), g.index(fi, i + 1, j + 1), g.index(fi, i, j + 1));
            }
    }
    const std::uint32_t nv = icosphere_vertex_count(f);
    if (normals != nullptr)
        for (std::uint32_t k = 0; k < 3 * nv; ++k) normals[k] = positions[k];
    out = mesh{};
    out.positions = positions;
    out.normals = normals;
    out.indices = indices;
    out.vertex_count = nv;
    out.triangle_count = t;
    return status::ok;
}

} // namespace q3d::meshes
