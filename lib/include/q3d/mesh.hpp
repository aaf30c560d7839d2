// q3d/mesh.hpp - meshes as const arrays that live in flash.
//
// Positions are int16 triples in q2_14 (value = raw / 16384, so [-2, 2)) multiplied by a per-mesh
// q16_16 `scale` to give object units; tools fit meshes into [-1, 1] and keep the real size in scale.
// Triangles are uint16 index triples, counter-clockwise when seen from the front (see q3d.hpp).
// Normals (optional) are q2_14 unit vectors per vertex; colours (optional) are RGB888 per vertex.
// Nothing here is owned by the library: the arrays are the caller's (typically `static const`).
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"

namespace q3d {

struct mesh {
    const std::int16_t* positions = nullptr;  // 3 * vertex_count, q2_14
    const std::uint16_t* indices = nullptr;   // 3 * triangle_count
    const std::int16_t* normals = nullptr;    // 3 * vertex_count, q2_14 unit vectors, or nullptr
    const std::uint8_t* colors = nullptr;     // 3 * vertex_count, RGB888, or nullptr
    std::uint32_t vertex_count = 0;          // at most 65536 (16-bit indices)
    std::uint32_t triangle_count = 0;
    q16_16 scale = q16_16::one();             // object units per 1.0 of position
};

} // namespace q3d
