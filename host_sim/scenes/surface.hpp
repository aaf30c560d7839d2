// host_sim/scenes/surface.hpp - helpers the procedural scenes share: a parametric grid into triangles,
// oriented by a known outward direction.
#pragma once
#include <functional>

#include "mesh_io/raw_mesh.hpp"

namespace q3d::sim {

struct surface_point {
    raw_vec3 position;
    raw_vec3 outward;  // any vector on the outer side (need not be unit)
};

// Sample f on an (nu + 1) x (nv + 1) grid of (u, v) in [0, 1]^2 and append two triangles per cell to
// `mesh`, each wound counter-clockwise seen from the side `outward` points to. When `with_normals`,
// the normalised outward vectors become the corners' normals (an analytic surface). Duplicate points
// (seams, poles) are left for fit_mesh to weld.
void add_grid(raw_mesh& mesh, int nu, int nv, const std::function<surface_point(double u, double v)>& f,
              bool with_normals);

} // namespace q3d::sim
