// host_sim/mesh_io/normals.hpp - per-vertex normals of a fitted mesh.
#pragma once
#include <cstddef>

#include "scenes/host_mesh.hpp"

namespace q3d::sim {

// Area-weighted vertex normals from the q2_14 positions by lib/'s q3d::compute_vertex_normals
// (q3d/geometry/normals.hpp), so the host gets exactly what firmware computing them on the chip gets.
// Meshes beyond what that function accepts (more than 2^24 triangles) use the same exact integer sums
// normalised in double instead. Replaces mesh.normals.
void compute_normals(host_mesh& mesh);

// Normals with creases: each corner gets the area-weighted sum of the face normals around its vertex
// whose angle to its own face's normal is at most `crease_degrees` (normalised in double, rounded to
// q2_14); corners of one vertex that end with different normals get a vertex each (colours copied).
// False (mesh unchanged) when that would need more than `max_vertices` vertices.
bool compute_creased_normals(host_mesh& mesh, double crease_degrees, std::size_t max_vertices);

} // namespace q3d::sim
