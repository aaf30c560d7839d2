// tests/scene/scene_support.hpp - what the front-door tests share: an image hash and a 162-vertex
// icosphere whose arrays live in the object.
#pragma once
#include <cstdint>
#include <vector>

#include "q3d/meshes/icosphere.hpp"
#include "q3d/target.hpp"

namespace q3d_test {

[[nodiscard]] inline std::uint32_t fnv(const std::vector<q3d::rgb565>& px) {
    std::uint32_t x = 2166136261u;
    for (q3d::rgb565 p : px) x = (x ^ p.v) * 16777619u;
    return x;
}

struct sphere {
    std::int16_t pos[3 * 162], nrm[3 * 162];
    std::uint16_t idx[3 * 320];
    q3d::mesh m;
    sphere() { (void)q3d::meshes::make_icosphere(4, pos, nrm, idx, 162, 320, m); }
};

} // namespace q3d_test
