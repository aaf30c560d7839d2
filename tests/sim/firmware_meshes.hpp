// tests/sim/firmware_meshes.hpp - meshes compiled from meshc's generated headers in a firmware-style
// translation unit (firmware_meshes.cpp: no exceptions, no RTTI, lib/'s warnings).
#pragma once
#include <cstdint>

#include "q3d/mesh.hpp"

namespace q3d::test_firmware {

const q3d::mesh& teapot();  // q3d-sim meshc --scene teapot --name teapot_flash
const q3d::mesh& bunny();   // q3d-sim meshc host_sim/assets/bunny.obj --name bunny_flash
const q3d::mesh* bunny_lods();  // q3d-sim meshc host_sim/assets/bunny.obj --lods 3 --name bunny_lod
std::uint32_t bunny_lod_count();

} // namespace q3d::test_firmware
