// The look-at matrix (see q3d/geometry/camera.hpp).
#include "q3d/geometry/camera.hpp"

#include <cstdint>

#include "q3d/geometry/wide.hpp"

namespace q3d {

namespace {

constexpr int axis_bits = 30;  // unit axes carry 30 fraction bits

// a x b for int64 components whose products fit: |a|, |b| < 2^31.
void cross_wide(const std::int64_t a[3], const std::int64_t b[3], std::int64_t out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

bool unit_axis(const std::int64_t v[3], std::int64_t out[3]) {
    std::int32_t n[3]{};
    if (!geo::normalize_wide(v[0], v[1], v[2], axis_bits, n)) return false;
    for (int i = 0; i < 3; ++i) out[i] = n[i];
    return true;
}

q16_16 axis_entry(std::int64_t a) {
    return q16_16::from_raw(geo::sat32(detail::shr_round(a, axis_bits - 16)));
}

// -(axis . eye) in q16_16: axis 2.30 times eye 16.16; each product < 2^61, the sum < 2^63.
q16_16 translation_entry(const std::int64_t axis[3], vec3_16 eye) {
    const std::int64_t s = axis[0] * eye.x.raw() + axis[1] * eye.y.raw() + axis[2] * eye.z.raw();
    return q16_16::from_raw(geo::sat32(detail::shr_round(-s, axis_bits)));
}

} // namespace

status look_at(vec3_16 eye, vec3_16 target, vec3_16 up, mat4& out) {
    const std::int64_t dir[3] = {std::int64_t(target.x.raw()) - eye.x.raw(), std::int64_t(target.y.raw()) - eye.y.raw(),
                                 std::int64_t(target.z.raw()) - eye.z.raw()};
    std::int64_t f[3]{}, s[3]{}, u[3]{}, tmp[3]{};
    if (!unit_axis(dir, f)) return status::bad_argument;
    const std::int64_t upv[3] = {up.x.raw(), up.y.raw(), up.z.raw()};
    cross_wide(f, upv, tmp);
    if (!unit_axis(tmp, s)) return status::bad_argument;
    cross_wide(s, f, tmp);  // exact, |.| < 2^61; already unit up to rounding, normalised once more
    if (!unit_axis(tmp, u)) return status::bad_argument;

    mat4 m = identity4();
    const std::int64_t* rows[3] = {s, u, f};
    for (int r = 0; r < 3; ++r) {
        const std::int64_t sign = r == 2 ? -1 : 1;  // the third row is -f
        std::int64_t axis[3] = {sign * rows[r][0], sign * rows[r][1], sign * rows[r][2]};
        for (int c = 0; c < 3; ++c) m.m[r][c] = axis_entry(axis[c]);
        m.m[r][3] = translation_entry(axis, eye);
    }
    out = m;
    return status::ok;
}

} // namespace q3d
