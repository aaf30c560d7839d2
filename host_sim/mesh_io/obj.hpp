// host_sim/mesh_io/obj.hpp - Wavefront OBJ text to a raw_mesh.
//
// Reads: v x y z [w | r g b] (vertex colours, 0..1 or 0..255, kept when every vertex has them), vn, vt (checked, otherwise unused), f with corners
// v, v/vt, v//vn, v/vt/vn, positive and negative (relative) indices, polygons of any size (triangulated,
// concave ones too: triangulate.hpp). o, g, s, mtllib, usemtl, l, p and other statements are ignored;
// an unknown statement gives one warning. Comments, blank lines, CRLF, a missing final newline and long
// lines are fine. Refused with "NAME:LINE: reason": UTF-16 / non-UTF-8 text, text in number fields,
// non-finite numbers, index 0 or out of range, more than max_raw_vertices / max_raw_triangles, a file
// without faces.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "mesh_io/raw_mesh.hpp"

namespace q3d::sim {

bool parse_obj(std::string_view text, const std::string& name, raw_mesh& out, std::vector<std::string>& warnings,
               std::string& err);

} // namespace q3d::sim
