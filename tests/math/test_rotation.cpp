// tests/math/test_rotation.cpp - rotation matrices, transpose, orthonormalize under long drift.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "q3d/math/orthonormal.hpp"
#include "q3d/math/rotation.hpp"

using namespace q3d;

namespace {
vec3_16 v16(int x, int y, int z) { return {q16_16::from_int(x), q16_16::from_int(y), q16_16::from_int(z)}; }

// Largest |M * M^T - I| element, in q16_16 LSB (computed in double).
double orthonormality_error(const mat3& m) {
    double worst = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double s = 0;
            for (int k = 0; k < 3; ++k) s += double(m.m[i][k].raw()) * m.m[j][k].raw();
            worst = std::fmax(worst, std::fabs(s / 65536.0 - (i == j ? 65536.0 : 0.0)));
        }
    return worst;
}
} // namespace

TEST(Rotation, QuarterTurnsMapAxes) {
    EXPECT_EQ(rotation3_z(16384) * v16(1, 0, 0), v16(0, 1, 0));
    EXPECT_EQ(rotation3_x(16384) * v16(0, 1, 0), v16(0, 0, 1));
    EXPECT_EQ(rotation3_y(16384) * v16(0, 0, 1), v16(1, 0, 0));
    const vec4_16 p{q16_16::one(), q16_16::from_int(0), q16_16::from_int(0), q16_16::one()};
    const vec4_16 r = rotation_z(32768) * p;
    EXPECT_EQ(r.x, -q16_16::one());
    EXPECT_EQ(r.w, q16_16::one());
    EXPECT_EQ(rotation_x(0).m[3][3], q16_16::one());
    EXPECT_EQ(rotation_y(100).m[1][1], q16_16::one());
}

TEST(Rotation, TransposeIsInverseWithinRounding) {
    for (std::uint32_t a = 0; a < 65536; a += 257) {
        const mat3 r = rotation3_x(static_cast<std::uint16_t>(a)) * rotation3_y(static_cast<std::uint16_t>(a * 3));
        EXPECT_LE(orthonormality_error(r), 4.0) << a;
        const mat3 t = transpose(transpose(r));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) EXPECT_EQ(t.m[i][j], r.m[i][j]);
    }
    const mat4 m = rotation_z(1234);
    EXPECT_EQ(transpose(m).m[0][1], m.m[1][0]);
}

// 10^4 small rotations composed: without the fix-up the drift grows; with orthonormalize after each
// step the error stays bounded.
TEST(Orthonormalize, TenThousandRotationsStayBounded) {
    const mat3 step = rotation3_x(97) * rotation3_y(211) * rotation3_z(33);
    mat3 drifting = identity3(), fixed = identity3();
    double worst_fixed = 0;
    for (int i = 0; i < 10000; ++i) {
        drifting = step * drifting;
        fixed = step * fixed;
        ASSERT_EQ(orthonormalize(fixed), status::ok);
        worst_fixed = std::fmax(worst_fixed, orthonormality_error(fixed));
    }
    const double drift = orthonormality_error(drifting);
    std::printf("q3d-math: 10^4 rotations: drift without orthonormalize %.1f LSB, with %.2f LSB (worst)\n", drift,
                worst_fixed);
    RecordProperty("orthonormalized_max_lsb", std::to_string(worst_fixed));
    EXPECT_LE(worst_fixed, 3.0);
    EXPECT_GT(drift, worst_fixed);
}

TEST(Orthonormalize, DegenerateLeavesMatrixUnchanged) {
    mat3 z{};
    EXPECT_EQ(orthonormalize(z), status::bad_argument);
    mat3 p = identity3();
    p.m[1][0] = p.m[0][0];
    p.m[1][1] = q16_16::from_int(0);  // row 1 == row 0
    const mat3 before = p;
    EXPECT_EQ(orthonormalize(p), status::bad_argument);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_EQ(p.m[i][j], before.m[i][j]);
    mat4 m4 = rotation_z(5000);
    m4.m[0][3] = q16_16::from_int(7);
    EXPECT_EQ(orthonormalize(m4), status::ok);
    EXPECT_EQ(m4.m[0][3], q16_16::from_int(7));
}

TEST(Orthonormalize, KeepsHandedness) {
    mat3 r = identity3();
    r.m[2][2] = -q16_16::one();  // a reflection stays one
    ASSERT_EQ(orthonormalize(r), status::ok);
    EXPECT_EQ(r.m[2][2], -q16_16::one());
}
