// host_sim/scenes/host_mesh.hpp - a mesh owned by host vectors, viewable as a q3d::mesh.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "q3d/mesh.hpp"

namespace q3d::sim {

struct host_mesh {
    std::vector<std::int16_t> positions;  // q2_14 xyz, fitted into [-1, 1]
    std::vector<std::int16_t> normals;    // q2_14 unit xyz per vertex (empty: none)
    std::vector<std::uint8_t> colors;     // RGB888 per vertex (empty: none)
    std::vector<std::uint16_t> indices;   // CCW triangles
    q16_16 scale = q16_16::one();
    std::string scale_note;  // set by the fit when `scale` is far from the file's half-size (meshc warns)

    q3d::mesh view() const {
        q3d::mesh m;
        m.positions = positions.data();
        m.indices = indices.data();
        m.normals = normals.empty() ? nullptr : normals.data();
        m.colors = colors.empty() ? nullptr : colors.data();
        m.vertex_count = static_cast<std::uint32_t>(positions.size() / 3);
        m.triangle_count = static_cast<std::uint32_t>(indices.size() / 3);
        m.scale = scale;
        return m;
    }
};

} // namespace q3d::sim
