// q3d/geometry/camera.hpp - the look-at view matrix.
//
// look_at(eye, target, up) builds the right-handed view matrix (conventions in q3d.hpp): the camera at
// `eye` looks down its -Z axis towards `target`, +Y is the component of `up` orthogonal to the view
// direction, +X = forward x up points right. With column vectors, view * p takes world to view space:
//     rows  [ s, -s.eye ]  [ u, -u.eye ]  [ -f, f.eye ]  [ 0 0 0 1 ]
//     f = normalize(target - eye), s = normalize(f x up), u = s x f
// Precision: f, s and u are computed as 30-bit unit vectors from exact 64-bit differences and cross
// products, then rounded once to q16_16 (ties toward +infinity); the translation column is an exact
// 64-bit dot product of the 30-bit axes with eye, rounded once. Measured against double
// (tests/geometry/test_camera.cpp, 20000 seeded random cameras up to 1700 units from the origin):
// rotation entries within 0.5 LSB (correctly rounded), translation entries within 0.5 + 3e-4 * |eye|
// LSB (|eye| in units; worst seen 0.8 LSB).
// Cost: per-draw work (64-bit multiplies, three 64-bit square roots).
#pragma once
#include "q3d/mat.hpp"
#include "q3d/status.hpp"
#include "q3d/vec.hpp"

namespace q3d {

// status::bad_argument (out untouched) when eye == target or up is parallel to the view direction
// (or zero).
[[nodiscard]] status look_at(vec3_16 eye, vec3_16 target, vec3_16 up, mat4& out);

} // namespace q3d
