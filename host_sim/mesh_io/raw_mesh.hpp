// host_sim/mesh_io/raw_mesh.hpp - a mesh as a file describes it, before fitting into 16 bits.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace q3d::sim {

struct raw_vec3 {
    double x = 0, y = 0, z = 0;
};

// Triangles index `positions`; `corner_normals` (when not empty) holds one normal index per corner
// (3 per triangle) into `normals`, or -1 where the file gave none. Positions are in file units.
struct raw_mesh {
    std::vector<raw_vec3> positions;
    std::vector<raw_vec3> normals;
    std::vector<std::uint32_t> triangles;     // 3 per triangle
    std::vector<std::int32_t> corner_normals; // empty, or 3 per triangle
    std::vector<raw_vec3> colors;             // empty, or one RGB per position, each channel 0..1
};

// The loaders' limits: counts above these are "absurd" and refused before any allocation grows.
inline constexpr std::size_t max_raw_vertices = std::size_t(1) << 24;
inline constexpr std::size_t max_raw_triangles = std::size_t(1) << 24;

// "name:line: reason" (line 0: "name: reason").
std::string located(const std::string& name, std::size_t line, const std::string& reason);

} // namespace q3d::sim
