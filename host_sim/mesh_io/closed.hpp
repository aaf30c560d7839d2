// host_sim/mesh_io/closed.hpp - whether a mesh is closed (watertight and consistently wound), which
// decides --cull auto.
#pragma once
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

// True when every edge of a non-degenerate triangle, with vertices compared by position (a fitted mesh
// splits a vertex where its normals differ), is used exactly once in each direction: a closed, oriented
// surface, whose back faces are never visible from outside.
bool is_closed(const host_mesh& m);

} // namespace q3d::sim
