// host_sim/mesh_io/meshc.hpp - write a host_mesh as a C++ header of const arrays in q3d::mesh form.
//
// The header holds, at namespace scope and prefixed by NAME:
//   inline constexpr std::int16_t  NAME_positions[3 * V];   q2_14
//   inline constexpr std::int16_t  NAME_normals[3 * V];     q2_14 unit vectors
//   inline constexpr std::uint8_t  NAME_colors[3 * V];      only when the mesh has colours
//   inline constexpr std::uint16_t NAME_indices[3 * T];
//   inline constexpr q3d::mesh     NAME = {...};
// With levels of detail (mesh_lods_header), one vertex array (coarsest level's vertices first) and per
// level an index array and a mesh:
//   inline constexpr std::uint16_t NAME_lodK_indices[3 * T_K];
//   inline constexpr std::uint32_t NAME_lod_count = N;
//   inline constexpr q3d::mesh     NAME_lods[N] = {...};   level K uses the first V_K vertices
//   inline constexpr q3d::mesh     NAME = NAME_lods[0];
// and firmware draws NAME_lods[q3d::pick_lod(diameter_px, full_px, NAME_lod_count)] (q3d/lod.hpp).
// `inline constexpr` arrays are read-only data (flash on a microcontroller) and one copy however many
// translation units include the header. The arrays' bytes are the "flash size" reported.
#pragma once
#include <cstddef>
#include <string>

#include "mesh_io/mesh_opt.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

// Whether `name` is a valid C++ identifier that is not a keyword we know of (meshc's --name).
bool is_valid_mesh_name(const std::string& name);

// The header text. `source` names where the mesh came from (a comment). `flash_bytes` gets the size of
// the arrays.
std::string mesh_header(const host_mesh& mesh, const std::string& name, const std::string& source,
                        std::size_t& flash_bytes);

// The header of a chain of levels (mesh_opt.hpp's make_lods).
std::string mesh_lods_header(const lod_chain& lods, const std::string& name, const std::string& source,
                             std::size_t& flash_bytes);

} // namespace q3d::sim
