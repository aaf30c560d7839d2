// host_sim/mesh_io/normals.hpp - per-vertex normals of a fitted mesh.
#pragma once
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

// Area-weighted vertex normals from the q2_14 positions by lib/'s q3d::compute_vertex_normals
// (q3d/geometry/normals.hpp), so the host gets exactly what firmware computing them on the chip gets.
// Meshes beyond what that function accepts (more than 2^24 triangles) use the same exact integer sums
// normalised in double instead. Replaces mesh.normals.
void compute_normals(host_mesh& mesh);

} // namespace q3d::sim
