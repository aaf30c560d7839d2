// host_sim/mesh_io/fit.hpp - fit a raw_mesh (file units, doubles) into a host_mesh (q2_14, 16-bit
// indices, per-vertex normals).
//
// What it does, in order:
//  1. One output vertex per distinct (position, file normal) pair used by a triangle; unused vertices
//     (point clouds, objects without faces) are dropped.
//  2. Centre on the bounding box and scale so the largest half-extent is 1.0 (raw 16384); `scale` keeps
//     the half-extent in file units (q16_16, saturated, with a warning when it does not fit).
//  3. Round to the q2_14 grid (to nearest). Distinct file vertices that land on one grid point are merged
//     and triangles that lose a corner that way are dropped - both counted in a warning ("features
//     smaller than 1/16384 of the model").
//  4. More than 65536 vertices (what 16-bit indices reach): meshoptimizer's simplifier (mesh_opt.hpp)
//     collapses edges until the used vertices fit, with a warning saying the counts and its error. Where
//     it stalls (a triangle soup: no shared edges to collapse), vertex clustering on a coarser grid,
//     doubling its step until the count fits, with a warning saying the step and the counts.
//  5. Normals: the file's (normalised, rounded to q2_14) when every corner has one; otherwise computed
//     from the fitted positions (normals.hpp) - the same integer positions firmware gets - smooth
//     everywhere, or sharp across edges steeper than `crease_degrees` (> 0).
//  6. Vertex colours (when the file has them for every vertex) become RGB888, rounded to nearest.
#pragma once
#include <string>
#include <vector>

#include "mesh_io/raw_mesh.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

inline constexpr std::size_t max_mesh_vertices = 65536;

bool fit_mesh(const raw_mesh& in, const std::string& name, host_mesh& out, std::vector<std::string>& warnings,
              std::string& err, double crease_degrees = 0);

} // namespace q3d::sim
