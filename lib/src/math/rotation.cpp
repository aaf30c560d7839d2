// lib/src/math/rotation.cpp - rotation matrices about the principal axes (see q3d/math/rotation.hpp).
#include "q3d/math/rotation.hpp"

namespace q3d {

namespace {
const q16_16 zero16 = q16_16::from_raw(0);
} // namespace

mat3 rotation3_x(std::uint16_t angle) {
    const q16_16 s = sin_q16_16(angle), c = cos_q16_16(angle);
    return mat3{{{q16_16::one(), zero16, zero16}, {zero16, c, -s}, {zero16, s, c}}};
}

mat3 rotation3_y(std::uint16_t angle) {
    const q16_16 s = sin_q16_16(angle), c = cos_q16_16(angle);
    return mat3{{{c, zero16, s}, {zero16, q16_16::one(), zero16}, {-s, zero16, c}}};
}

mat3 rotation3_z(std::uint16_t angle) {
    const q16_16 s = sin_q16_16(angle), c = cos_q16_16(angle);
    return mat3{{{c, -s, zero16}, {s, c, zero16}, {zero16, zero16, q16_16::one()}}};
}

mat4 rotation_x(std::uint16_t angle) { return to_mat4(rotation3_x(angle)); }
mat4 rotation_y(std::uint16_t angle) { return to_mat4(rotation3_y(angle)); }
mat4 rotation_z(std::uint16_t angle) { return to_mat4(rotation3_z(angle)); }

} // namespace q3d
