// q3d/math/rotation.hpp - rotation matrices from binary angles, and transposes.
//
// Conventions: right-handed axes, column vectors (p' = M * p, see mat.hpp), a positive angle turns
// counter-clockwise when seen from the positive end of the axis looking at the origin (rotation_z
// of a quarter turn takes +x to +y). Angles: a full turn = 65536 (trig.hpp).
// Elements are q16_16 from sin_q16_16 / cos_q16_16 (error <= 1 LSB of q16_16 each, exact 0 and +-1
// at quarter turns). Cost: two table-interpolated sines; per-draw / per-object work.
// transpose(): exact. For an orthonormal (rotation) matrix it is the inverse.
#pragma once
#include <cstdint>

#include "q3d/mat.hpp"
#include "q3d/math/trig.hpp"

namespace q3d {

[[nodiscard]] mat3 rotation3_x(std::uint16_t angle);
[[nodiscard]] mat3 rotation3_y(std::uint16_t angle);
[[nodiscard]] mat3 rotation3_z(std::uint16_t angle);

// The 3x3 rotation in the upper-left block, w row/column of the identity.
[[nodiscard]] mat4 rotation_x(std::uint16_t angle);
[[nodiscard]] mat4 rotation_y(std::uint16_t angle);
[[nodiscard]] mat4 rotation_z(std::uint16_t angle);

// A mat4 with `linear` in its upper-left block and identity elsewhere.
[[nodiscard]] constexpr mat4 to_mat4(const mat3& linear) {
    mat4 r = identity4();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = linear.m[i][j];
    return r;
}

[[nodiscard]] constexpr mat3 transpose(const mat3& a) {
    mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[j][i];
    return r;
}

[[nodiscard]] constexpr mat4 transpose(const mat4& a) {
    mat4 r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = a.m[j][i];
    return r;
}

} // namespace q3d
