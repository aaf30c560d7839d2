// host_sim/scenes/scene_builders.hpp - the scenes' geometry before fitting (internal to scenes/).
#pragma once
#include <cstdint>

#include "mesh_io/raw_mesh.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

raw_mesh build_sphere();
raw_mesh build_torus();
raw_mesh build_cube();
// The geodesic sphere of meshes/icosphere.hpp: 20 * frequency^2 triangles (frequency 2: 80 faces).
raw_mesh build_icosphere(int frequency);
// Newell's teapot, `segments` x `segments` quads per patch, y up, spout toward +x.
raw_mesh build_teapot(int segments);
// The watertightness fan, already in q2_14 (it must reach past [-1, 1], so it is not fitted).
host_mesh build_fan(std::uint32_t seed);

} // namespace q3d::sim
