// q3d/math/orthonormal.hpp - re-orthonormalising matrices built by repeated rotation.
//
// Products of many rotations drift (each product rounds to q16_16): rows slowly lose unit length and
// orthogonality. orthonormalize() applies Gram-Schmidt to the rows, in order r0, r1, r2:
//   r0 = normalize(r0); r1 = normalize(r1 - (r1.r0) r0); r2 = normalize(r2 - (r2.r0) r0 - (r2.r1) r1)
// with 64-bit dot products and normalize_16 (q16_16, rounded to nearest). Handedness is kept (a
// reflection stays a reflection). Afterwards |M * M^T - I| <= 2.25 LSB of q16_16 per element
// (measured: 10^4 composed rotations orthonormalised every step; 17474 LSB of drift without; the
// test asserts <= 3). Scale is removed: use it on pure rotations.
// A zero row, or a row that is a linear combination of the earlier ones (exactly zero after the
// projections), gives status::bad_argument and leaves the matrix unchanged.
// The mat4 overload works on the upper-left 3x3 block; the rest is untouched.
// Cost: setup (64-bit multiplies, three isqrt64, nine 64-bit divides); per-draw work.
#pragma once

#include "q3d/mat.hpp"
#include "q3d/status.hpp"

namespace q3d {

[[nodiscard]] status orthonormalize(mat3& m);
[[nodiscard]] status orthonormalize(mat4& m);

} // namespace q3d
