// q3d/geometry/projection.hpp - perspective and orthographic projection matrices.
//
// Both map right-handed view space (camera looking down -Z, +Y up) to clip space with the depth range
// 0 <= Z <= W: the near plane goes to Z = 0 (depth 0), the far plane to Z = W (depth 65535).
//
// perspective(fov_y, aspect, near, far):
//     [ f/aspect 0  0  0 ]    f = cot(fov_y / 2)
//     [ 0        f  0  0 ]    A = -far / (far - near)
//     [ 0        0  A  B ]    B = -far * near / (far - near)
//     [ 0        0 -1  0 ]    (W = -z_view: the distance in front of the camera)
//   fov_y is the vertical field of view as a binary angle (65536 = a full turn, so 10923 ~ 60 degrees),
//   1 <= fov_y <= 32767; aspect = width / height > 0; 0 < near < far.
//   f comes from 30-bit cos(t) and sin(t)/t (Taylor series in 64-bit integers, t = fov_y * pi / 65536)
//   and an exact division: relative error <= 2^-27 before its final rounding to q16_16. (The per-pixel
//   sin table of math/trig.hpp is 2^-17 accurate: too coarse for f at narrow fields of view.)
// orthographic(left, right, bottom, top, near, far): the box [left, right] x [bottom, top] x
//   [-far, -near] of view space to [-1, 1]^2 x [0, 1], W = 1. left < right, bottom < top, near < far.
//
// Every entry is computed in 64 bits from the inputs and rounded once to nearest (ties toward +infinity).
// Measured against double (tests/geometry/test_projection.cpp): f within 0.5 + f * 2^-27 LSB (all 32767
// fields of view: worst 0.518 LSB); f/aspect within 0.5 + that / aspect; every other entry, and all of
// orthographic(), within 0.5 LSB (correctly rounded).
// status::bad_argument (out untouched) for an input outside its range or an entry that does not fit
// q16_16 (for example a box narrower than 2^-14). Cost: per-draw work.
#pragma once
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/mat.hpp"
#include "q3d/status.hpp"

namespace q3d {

// A binary angle: 65536 units per full turn (so uint16 wraps exactly like the angle).
using binary_angle = std::uint16_t;

// Degrees to binary angle, rounded to nearest: a compile-time convenience for integer degrees.
[[nodiscard]] constexpr binary_angle degrees(int deg) {
    return static_cast<binary_angle>(((std::int64_t(deg) * 65536 + 180) / 360) & 0xFFFF);
}

[[nodiscard]] status perspective(binary_angle fov_y, q16_16 aspect, q16_16 near_plane, q16_16 far_plane, mat4& out);

[[nodiscard]] status orthographic(q16_16 left, q16_16 right, q16_16 bottom, q16_16 top, q16_16 near_plane,
                                  q16_16 far_plane, mat4& out);

// cot(fov_y / 2) in q16_16, the focal length of perspective(); bad_argument outside 1..32767.
[[nodiscard]] status focal_length(binary_angle fov_y, q16_16& out);

} // namespace q3d
