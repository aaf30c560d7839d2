// lib/src/math/orthonormal.cpp - Gram-Schmidt on the rows of a 3x3 block (see q3d/math/orthonormal.hpp).
#include "q3d/math/orthonormal.hpp"

#include <cstdint>

#include "q3d/math/normalize.hpp"
#include "q3d/vec.hpp"

namespace q3d {

namespace {

vec3_16 row(const q16_16 (&r)[3]) { return {r[0], r[1], r[2]}; }

// v - (v.u) u for a q16_16 unit vector u: the coefficient is rounded once, the products are exact
// 64-bit values rounded once per component.
vec3_16 reject(vec3_16 v, vec3_16 u) {
    const q16_16 k = dot(v, u);
    auto comp = [&](q16_16 a, q16_16 b) {
        const std::int64_t p = std::int64_t(a.raw()) * 65536 - std::int64_t(k.raw()) * b.raw();
        return q16_16::from_raw(detail::wrap_to<std::int32_t>(detail::shr_round(p, 16)));
    };
    return {comp(v.x, u.x), comp(v.y, u.y), comp(v.z, u.z)};
}

bool is_zero(vec3_16 v) { return v.x.raw() == 0 && v.y.raw() == 0 && v.z.raw() == 0; }

} // namespace

status orthonormalize(mat3& m) {
    const vec3_16 r0 = row(m.m[0]);
    if (is_zero(r0)) return status::bad_argument;
    const vec3_16 u0 = normalize_16(r0);
    const vec3_16 p1 = reject(row(m.m[1]), u0);
    if (is_zero(p1)) return status::bad_argument;
    const vec3_16 u1 = normalize_16(p1);
    const vec3_16 p2 = reject(reject(row(m.m[2]), u0), u1);
    if (is_zero(p2)) return status::bad_argument;
    const vec3_16 u2 = normalize_16(p2);
    const vec3_16 out[3] = {u0, u1, u2};
    for (int i = 0; i < 3; ++i) {
        m.m[i][0] = out[i].x;
        m.m[i][1] = out[i].y;
        m.m[i][2] = out[i].z;
    }
    return status::ok;
}

status orthonormalize(mat4& m) {
    mat3 a = linear_part(m);
    const status s = orthonormalize(a);
    if (s != status::ok) return s;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m.m[i][j] = a.m[i][j];
    return status::ok;
}

} // namespace q3d
