// host_sim/mesh_io/load.hpp - load a mesh file (any format assimp reads) into a fitted host_mesh.
//
// The whole path: read the file (size-capped), detect the format, parse - OBJ and STL by the built-in
// parsers (obj.hpp / stl.hpp: line-numbered errors, strict number fields), every other format (glTF 2.0,
// FBX, COLLADA, PLY, 3DS, OFF, ...) through assimp (assimp_read.hpp) - weld, triangulate, fit into the
// 16-bit range (fit.hpp), compute normals when the file has none.
// Errors are one line "FILE:LINE: reason" (or "FILE: reason" when no line applies), ready to be
// prefixed with "q3d-sim: ". Warnings (precision lost, vertices merged, ...) are appended to `warnings`.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "mesh_io/load_options.hpp"
#include "mesh_io/raw_mesh.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

// Files larger than this are refused while reading (a 256 MiB binary STL is 5 M triangles: far beyond a
// 16-bit-indexed mesh even after merging), so memory stays bounded whatever the input.
inline constexpr std::size_t max_mesh_file_bytes = std::size_t(256) << 20;

enum class mesh_format { unknown, obj, stl, assimp };

// From the extension (.obj / .stl, any case; any other extension: assimp), else from the content
// (STL's "solid" or binary size, OBJ's statements; otherwise assimp, which tries every reader).
mesh_format detect_mesh_format(const std::string& path, std::string_view head);

// Parse in-memory file contents; `name` is what messages call the file.
bool parse_mesh(std::string_view data, mesh_format format, const std::string& name, raw_mesh& out,
                std::vector<std::string>& warnings, std::string& err);

// Read, parse and fit. False + err on any problem; never crashes or allocates without bound.
bool load_mesh(const std::string& path, host_mesh& out, std::vector<std::string>& warnings, std::string& err);
// The same with the choice of meshes, loader and crease angle (load_options.hpp; the simplifier's
// targets there are applied by the caller: mesh_opt.hpp).
bool load_mesh(const std::string& path, const mesh_load_options& options, host_mesh& out,
               std::vector<std::string>& warnings, std::string& err);

// The same from memory (used by the built-in bunny and the fuzzers).
bool load_mesh_data(std::string_view data, mesh_format format, const std::string& name, host_mesh& out,
                    std::vector<std::string>& warnings, std::string& err);
bool load_mesh_data(std::string_view data, mesh_format format, const std::string& name,
                    const mesh_load_options& options, host_mesh& out, std::vector<std::string>& warnings,
                    std::string& err);

} // namespace q3d::sim
