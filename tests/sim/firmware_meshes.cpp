// tests/sim/firmware_meshes.cpp - a firmware-style translation unit: it sees only lib/ and the headers
// meshc generated at build time, and is compiled with -fno-exceptions -fno-rtti and lib/'s warnings.
#include "firmware_meshes.hpp"

#include "bunny_flash.hpp"
#include "bunny_lod.hpp"
#include "teapot_flash.hpp"

namespace q3d::test_firmware {

const q3d::mesh& teapot() { return teapot_flash; }
const q3d::mesh& bunny() { return bunny_flash; }
const q3d::mesh* bunny_lods() { return bunny_lod_lods; }
std::uint32_t bunny_lod_count() { return bunny_lod_lod_count; }

} // namespace q3d::test_firmware
