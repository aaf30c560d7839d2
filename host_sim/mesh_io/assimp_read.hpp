// host_sim/mesh_io/assimp_read.hpp - every format assimp reads (glTF 2.0 .gltf/.glb, FBX, COLLADA .dae,
// PLY, 3DS, OFF, OBJ, STL, ...) to a raw_mesh.
//
// Assimp triangulates polygons and drops points and lines; the meshes of the scene (all, or the first
// one met walking the node tree: load_options.hpp) are moved by their nodes' accumulated transforms
// (normals by the inverse transpose; a mirroring transform flips the winding back to counter-clockwise)
// and joined. Positions with bit-identical coordinates are welded, so smooth normals can be computed
// across texture seams; the file's normals are kept when every mesh has them, vertex colours (set 0)
// when every mesh has them. A file assimp refuses gives "NAME: assimp cannot read it: REASON".
// Assimp runs in a child process (isolated.hpp): a file it crashes or loops on gives "NAME: the
// parser crashed on it (signal N, ...)" or "NAME: the parser did not finish within N s".
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "mesh_io/load_options.hpp"
#include "mesh_io/raw_mesh.hpp"

namespace q3d::sim {

// The file at `path` (assimp opens it, so a .gltf finds its .bin and textures beside it) of `bytes`
// bytes (the time limit: parse_time_limit).
bool read_with_assimp(const std::string& path, mesh_selection meshes, raw_mesh& out, std::vector<std::string>& warnings,
                      std::string& err, std::size_t bytes);

// From memory; the extension of `name` (if any) is assimp's hint for the format. `seconds` > 0 replaces
// the time limit (tests that feed it files it loops on).
bool parse_with_assimp(std::string_view data, const std::string& name, mesh_selection meshes, raw_mesh& out,
                       std::vector<std::string>& warnings, std::string& err, double seconds = 0);

} // namespace q3d::sim
