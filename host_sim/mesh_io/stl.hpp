// host_sim/mesh_io/stl.hpp - STL (binary and ASCII) to a raw_mesh with welded vertices.
//
// Detection: a file whose size is exactly 84 + 50 * (its triangle count) is binary, even when its
// header starts with "solid" (many CAD exporters write that); otherwise a file starting with "solid"
// is ASCII; otherwise binary. The triangle count is checked against the file size before anything is
// allocated, so a 100-byte file claiming 2^32 triangles is refused at once. Facet normals are ignored
// (often wrong in real files); vertices with bit-identical coordinates are welded so smooth normals can
// be computed. Errors: "NAME:LINE: reason" for ASCII, "NAME: triangle N: reason" for binary.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "mesh_io/raw_mesh.hpp"

namespace q3d::sim {

bool is_binary_stl(std::string_view data);

bool parse_stl(std::string_view data, const std::string& name, raw_mesh& out, std::vector<std::string>& warnings,
               std::string& err);

} // namespace q3d::sim
