// host_sim/mesh_io/triangulate.hpp - split a polygon (convex or concave, planar or nearly) into triangles.
#pragma once
#include <cstdint>
#include <vector>

#include "mesh_io/raw_mesh.hpp"

namespace q3d::sim {

// Polygons with more corners than this are fanned from their first corner instead of ear-clipped
// (ear clipping costs O(n^2)..O(n^3); a fan is right for the convex caps such files usually hold).
inline constexpr std::size_t max_ear_clip_corners = 256;

// Triangulate the polygon whose corners are `corners` (indices into `positions`), keeping its winding.
// Ear clipping runs in the polygon's best-fit plane (Newell's normal), so concave polygons come out right;
// a polygon with no ear left (self-intersecting, collinear) has its remaining corners fanned.
// Appends 3 corner positions (0..n-1 into `corners`) per triangle to `out`. Returns false when the fan
// fallback for large polygons was used.
bool triangulate_polygon(const std::vector<raw_vec3>& positions, const std::vector<std::uint32_t>& corners,
                         std::vector<std::uint32_t>& out);

} // namespace q3d::sim
