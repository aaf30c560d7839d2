// look_at vs a double-precision reference, its degenerate inputs, and its handedness.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "geo_seed.hpp"
#include "geo_support.hpp"
#include "q3d/geometry/camera.hpp"

using namespace q3d;
using namespace geo_test;

namespace {

dmat4 look_at_double(const double e[3], const double t[3], const double up[3]) {
    auto norm = [](double v[3]) {
        const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        for (int i = 0; i < 3; ++i) v[i] /= l;
    };
    auto cross = [](const double a[3], const double b[3], double o[3]) {
        o[0] = a[1] * b[2] - a[2] * b[1];
        o[1] = a[2] * b[0] - a[0] * b[2];
        o[2] = a[0] * b[1] - a[1] * b[0];
    };
    double f[3] = {t[0] - e[0], t[1] - e[1], t[2] - e[2]}, s[3], u[3];
    norm(f);
    cross(f, up, s);
    norm(s);
    cross(s, f, u);
    dmat4 m{};
    for (int c = 0; c < 3; ++c) {
        m[0][c] = s[c];
        m[1][c] = u[c];
        m[2][c] = -f[c];
    }
    m[0][3] = -(s[0] * e[0] + s[1] * e[1] + s[2] * e[2]);
    m[1][3] = -(u[0] * e[0] + u[1] * e[1] + u[2] * e[2]);
    m[2][3] = f[0] * e[0] + f[1] * e[1] + f[2] * e[2];
    m[3][3] = 1.0;
    return m;
}

} // namespace

TEST(GeometryCamera, LookAtMatchesDouble) {
    const std::uint32_t seed = geo_test::seed("GeometryCamera.LookAtMatchesDouble");
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-1000.0, 1000.0), unit(-1.0, 1.0);
    double worst_rot = 0, worst_trans = 0, worst_trans_excess = 0;
    for (int i = 0; i < 20000; ++i) {
        const double scale = i % 2 ? 1.0 : 0.01;  // half near the origin, half up to 1000 units away
        const vec3_16 eye = v3(pos(rng) * scale, pos(rng) * scale, pos(rng) * scale);
        const vec3_16 target = v3(pos(rng) * scale, pos(rng) * scale, pos(rng) * scale);
        const vec3_16 up = v3(unit(rng), unit(rng), unit(rng));
        const double e[3] = {to_d(eye.x), to_d(eye.y), to_d(eye.z)};
        const double t[3] = {to_d(target.x), to_d(target.y), to_d(target.z)};
        const double u[3] = {to_d(up.x), to_d(up.y), to_d(up.z)};
        // Skip nearly parallel configurations, where the double reference itself is ill-conditioned.
        const double f[3] = {t[0] - e[0], t[1] - e[1], t[2] - e[2]};
        const double c[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2], f[0] * u[1] - f[1] * u[0]};
        const double fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
        const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        if (std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) < 0.05 * fl * ul || fl < 0.01) continue;
        mat4 m{};
        ASSERT_EQ(look_at(eye, target, up, m), status::ok);
        const dmat4 ref = look_at_double(e, t, u);
        const double elen = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        for (int r = 0; r < 4; ++r)
            for (int k = 0; k < 4; ++k) {
                const double err = std::fabs(m.m[r][k].raw() - ref[r][k] * 65536.0);
                if (k < 3) {
                    worst_rot = std::fmax(worst_rot, err);
                    ASSERT_LE(err, 1.0) << "entry " << r << "," << k << " seed " << seed;
                } else {
                    const double bound = 0.5 + elen * std::ldexp(1.0, -10);
                    worst_trans = std::fmax(worst_trans, err);
                    worst_trans_excess = std::fmax(worst_trans_excess, (err - 0.5) / elen);
                    ASSERT_LE(err, bound) << "entry " << r << "," << k << " |eye| " << elen << " seed " << seed;
                }
            }
    }
    std::printf("look_at: rotation entries within %.3f LSB; translation within %.3f LSB, at most 0.5 + %.3g * |eye| LSB\n",
                worst_rot, worst_trans, worst_trans_excess);
}

TEST(GeometryCamera, DegenerateInputIsAStatus) {
    mat4 m = identity4();
    m.m[0][3] = q16_16::from_int(7);
    EXPECT_EQ(look_at(v3(1, 2, 3), v3(1, 2, 3), v3(0, 1, 0), m), status::bad_argument);
    EXPECT_EQ(look_at(v3(0, 0, 0), v3(0, 5, 0), v3(0, 1, 0), m), status::bad_argument);  // up parallel
    EXPECT_EQ(look_at(v3(0, 0, 0), v3(0, 0, -1), v3(0, 0, 0), m), status::bad_argument);  // zero up
    EXPECT_EQ(m.m[0][3], q16_16::from_int(7));  // untouched
}

TEST(GeometryCamera, RightHandedLookingDownMinusZ) {
    // From (0, 0, 5) towards the origin with +Y up: the identity rotation and a -5 shift in z.
    mat4 m{};
    ASSERT_EQ(look_at(v3(0, 0, 5), v3(0, 0, 0), v3(0, 1, 0), m), status::ok);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(m.m[r][c].raw(), r == c ? 65536 : 0);
    EXPECT_EQ(m.m[2][3].raw(), -5 * 65536);
    // The target is in front (negative view z), world +Y stays up, world +X is to the right.
    const vec4_16 target = m * vec4_16{q16_16::from_int(0), q16_16::from_int(0), q16_16::from_int(0), q16_16::one()};
    EXPECT_LT(target.z.raw(), 0);
    // Looking down +X from the origin: world +Z is to the right, world +Y up.
    ASSERT_EQ(look_at(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0), m), status::ok);
    const vec4_16 p = m * vec4_16{q16_16::from_int(2), q16_16::from_int(1), q16_16::from_int(-1), q16_16::one()};
    EXPECT_EQ(p.x.raw(), -65536);  // forward x up = +Z is right, so world -Z -> view -X
    EXPECT_EQ(p.y.raw(), 65536);   // world +Y -> view +Y
    EXPECT_EQ(p.z.raw(), -131072); // two units ahead
}
