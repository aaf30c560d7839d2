// q3d/geometry/normals.hpp - area-weighted vertex normals, computed on the host or on the chip.
//
// For each triangle (i0, i1, i2) the unnormalised face normal (p1 - p0) x (p2 - p0) (its length is twice
// the area, so summing it weights faces by area; its direction follows the CCW front-face rule) is
// added, exactly in 64-bit integers, to each of its three vertices; each sum is then normalised to a
// q2_14 unit vector (normalize via a 64-bit square root, each component rounded to nearest). A vertex
// that no triangle of non-zero area touches gets normal_default (+Z, see q3d/normal.hpp).
// Accuracy (tests/geometry/test_normals.cpp: cubes, spheres of 10..3122 vertices and seeded random
// meshes vs the same sum in double): within 0.5 LSB of q2_14 per component (correctly rounded as far as
// measured; the bound normalize_wide guarantees is 1 LSB).
//
// Memory: out_normals holds 3 * vertex_count int16 (caller-owned). With `scratch` (3 * vertex_count
// int64, caller-owned) the sums take one pass over the triangles; without it (nullptr) vertices are
// summed in blocks of 32 on the stack (768 bytes), one pass over the triangles per block:
// ceil(V / 32) passes, the price of needing no RAM beyond the output.
//
// status::bad_argument (nothing written) for null pointers with non-zero counts, vertex_count > 65536,
// triangle_count > 2^24 (keeps every sum below 2^58), or an index >= vertex_count.
// Cost: setup work (64-bit), not for per-frame use on large meshes.
#pragma once
#include <cstdint>

#include "q3d/mesh.hpp"
#include "q3d/status.hpp"

namespace q3d {

inline constexpr std::uint32_t max_normal_triangles = std::uint32_t(1) << 24;

[[nodiscard]] status compute_vertex_normals(const std::int16_t* positions, std::uint32_t vertex_count,
                                            const std::uint16_t* indices, std::uint32_t triangle_count,
                                            std::int16_t* out_normals, std::int64_t* scratch = nullptr);

// The same for a mesh's positions and indices (its own normals pointer is ignored).
[[nodiscard]] inline status compute_vertex_normals(const mesh& m, std::int16_t* out_normals,
                                                   std::int64_t* scratch = nullptr) {
    return compute_vertex_normals(m.positions, m.vertex_count, m.indices, m.triangle_count, out_normals, scratch);
}

} // namespace q3d
