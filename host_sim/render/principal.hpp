// host_sim/render/principal.hpp - the default view of a thin mesh: turn its thinnest principal axis
// toward the camera, so a planar or thin model is seen face-on instead of (nearly) edge-on.
//
// The principal axes are the eigenvectors of the vertices' covariance (positions in q2_14, Jacobi
// rotations in double: host side only); an axis's extent is the vertices' standard deviation along it.
// The rule: a mesh is thin when its smallest extent is below `thin_ratio` (1/5) of its largest - a
// plate, a leaf, a sign, a flat part; boxes, spheres, the teapot and the bunny are not, so their view
// stays the plain three-quarter one. A thin mesh gets the smallest rotation that takes its thinnest
// axis (signed toward +z) to +z, the view axis of yaw 0, pitch 0; the default three-quarter view
// (yaw 35, pitch 30) then sees the plate 35 and 30 degrees off face-on, however the file placed it.
#pragma once
#include "q3d/mat.hpp"
#include "q3d/mesh.hpp"

namespace q3d::sim {

inline constexpr double thin_ratio = 0.2;

struct principal_axes {
    double axis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // unit vectors, largest extent first
    double extent[3] = {0, 0, 0};                          // standard deviations, q2_14 units
};

principal_axes principal_axes_of(const q3d::mesh& m);

bool is_thin(const principal_axes& a);

// The rotation described above (q16_16, rows rounded to nearest); the identity when the mesh is not
// thin.
mat4 face_on_turn(const q3d::mesh& m);

} // namespace q3d::sim
