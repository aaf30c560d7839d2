// host_sim/scenes/scenes.hpp - the built-in scenes' meshes: sphere, torus, cube, teapot, bunny, fan.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "scenes/host_mesh.hpp"

namespace q3d::sim {

// The names `q3d-sim render --scene` accepts, in the order help lists them.
const std::vector<std::string>& scene_names();
// Build the named scene's mesh (fitted, with normals). `seed` matters for `fan` only. False + err when
// the name is unknown or an asset is missing.
bool make_scene_mesh(const std::string& name, std::uint32_t seed, host_mesh& out, std::string& err);

} // namespace q3d::sim
