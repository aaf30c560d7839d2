// perspective / orthographic vs double, the focal length over every field of view, and the depth range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "geo_seed.hpp"
#include "geo_support.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/geometry/viewport.hpp"

using namespace q3d;
using namespace geo_test;

TEST(GeometryProjection, FocalLengthEveryFieldOfView) {
    // Exhaustive over the 16-bit input: cot(fov * pi / 65536) in q16_16.
    double worst = 0;
    int worst_fov = 0;
    for (int fov = 1; fov < 32768; ++fov) {
        q16_16 f{};
        ASSERT_EQ(focal_length(static_cast<binary_angle>(fov), f), status::ok);
        const double ref = 1.0 / std::tan(fov * 3.14159265358979323846 / 65536.0) * 65536.0;
        const double err = std::fabs(f.raw() - ref);
        if (err > worst) {
            worst = err;
            worst_fov = fov;
        }
        // The final rounding plus a relative 2^-27 from the 30-bit cos and sin/t.
        ASSERT_LE(err, 0.5 + ref * std::ldexp(1.0, -27)) << "fov " << fov;
    }
    std::printf("focal_length: worst %.3f LSB at fov %d\n", worst, worst_fov);
    q16_16 f{};
    EXPECT_EQ(focal_length(0, f), status::bad_argument);
    EXPECT_EQ(focal_length(32768, f), status::bad_argument);
    EXPECT_EQ(focal_length(16384, f), status::ok);  // 90 degrees: f = 1 exactly
    EXPECT_EQ(f.raw(), 65536);
}

TEST(GeometryProjection, PerspectiveMatchesDouble) {
    const std::uint32_t seed = geo_test::seed("GeometryProjection.PerspectiveMatchesDouble");
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> fov_d(500, 30000);
    std::uniform_real_distribution<double> asp(0.25, 4.0), nr(0.05, 5.0), fr(1.5, 500.0);
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
        const int fov = fov_d(rng);
        const q16_16 aspect = q16(asp(rng)), n = q16(nr(rng));
        const q16_16 fa = q16(to_d(n) * fr(rng));
        mat4 m{};
        ASSERT_EQ(perspective(static_cast<binary_angle>(fov), aspect, n, fa, m), status::ok);
        const double f = 1.0 / std::tan(fov * 3.14159265358979323846 / 65536.0);
        const double dn = to_d(n), df = to_d(fa);
        dmat4 ref{};
        ref[0][0] = f / to_d(aspect);
        ref[1][1] = f;
        ref[2][2] = -df / (df - dn);
        ref[2][3] = -df * dn / (df - dn);
        ref[3][2] = -1.0;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) {
                // m00 also carries f's rounding divided by the aspect ratio.
                const double f_err = 0.5 + f * 65536.0 * std::ldexp(1.0, -27);  // focal_length's bound
                const double bound = (r == 0 && c == 0) ? 0.5 + f_err / to_d(aspect) : (r == 1 && c == 1) ? f_err : 0.5 + 1e-6;
                const double err = std::fabs(m.m[r][c].raw() - ref[r][c] * 65536.0);
                worst = std::fmax(worst, err);
                ASSERT_LE(err, bound) << r << "," << c << " seed " << seed;
            }
    }
    std::printf("perspective: worst entry error %.3f LSB\n", worst);
}

TEST(GeometryProjection, OrthographicMatchesDouble) {
    const std::uint32_t seed = geo_test::seed("GeometryProjection.OrthographicMatchesDouble");
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> c(-100.0, 100.0), sz(0.5, 200.0);
    for (int i = 0; i < 20000; ++i) {
        const double l = c(rng), b = c(rng), n = c(rng);
        const q16_16 L = q16(l), R = q16(l + sz(rng)), B = q16(b), T = q16(b + sz(rng)), N = q16(n), F = q16(n + sz(rng));
        mat4 m{};
        ASSERT_EQ(orthographic(L, R, B, T, N, F, m), status::ok);
        const double dl = to_d(L), dr = to_d(R), db = to_d(B), dt = to_d(T), dn = to_d(N), df = to_d(F);
        dmat4 ref{};
        ref[0][0] = 2 / (dr - dl);
        ref[0][3] = -(dr + dl) / (dr - dl);
        ref[1][1] = 2 / (dt - db);
        ref[1][3] = -(dt + db) / (dt - db);
        ref[2][2] = -1 / (df - dn);
        ref[2][3] = -dn / (df - dn);
        ref[3][3] = 1;
        for (int r = 0; r < 4; ++r)
            for (int k = 0; k < 4; ++k)
                ASSERT_LE(std::fabs(m.m[r][k].raw() - ref[r][k] * 65536.0), 0.5 + 1e-6) << r << "," << k << " seed " << seed;
    }
}

TEST(GeometryProjection, DepthZeroAtNearAnd65535AtFar) {
    mat4 p{}, o{};
    ASSERT_EQ(perspective(degrees(60), q16_16::ratio(4, 3), q16_16::ratio(1, 2), q16_16::from_int(50), p), status::ok);
    ASSERT_EQ(orthographic(q16_16::from_int(-2), q16_16::from_int(2), q16_16::from_int(-1), q16_16::from_int(1),
                           q16_16::ratio(1, 2), q16_16::from_int(50), o),
              status::ok);
    const viewport vp{0, 0, 64, 48};
    for (const mat4* m : {&p, &o}) {
        auto depth_at = [&](double z) {
            clip_vertex<0> c{};
            c.pos = *m * v4(0.1, 0.1, z, 1.0);
            screen_vertex<0> s{};
            EXPECT_TRUE(project_vertex(c, vp, 4, s));
            return int(s.z);
        };
        EXPECT_EQ(depth_at(-0.5), 0);
        EXPECT_EQ(depth_at(-50.0), 65535);
        EXPECT_EQ(depth_at(-0.4), 0);       // nearer than near: saturates (clipping removes it anyway)
        EXPECT_EQ(depth_at(-60.0), 65535);  // beyond far: saturates
        int prev = -1;
        for (double z = -0.5; z >= -50.0; z -= 0.25) {  // monotonic with distance
            const int d = depth_at(z);
            EXPECT_GE(d, prev) << z;
            prev = d;
        }
    }
}

TEST(GeometryProjection, BadArgumentsLeaveTheMatrixAlone) {
    mat4 m = identity4();
    const q16_16 one = q16_16::one(), two = q16_16::from_int(2);
    EXPECT_EQ(perspective(0, one, one, two, m), status::bad_argument);
    EXPECT_EQ(perspective(32768, one, one, two, m), status::bad_argument);
    EXPECT_EQ(perspective(degrees(60), q16_16::from_raw(0), one, two, m), status::bad_argument);
    EXPECT_EQ(perspective(degrees(60), one, q16_16::from_raw(0), two, m), status::bad_argument);
    EXPECT_EQ(perspective(degrees(60), one, two, one, m), status::bad_argument);
    EXPECT_EQ(orthographic(one, one, one, two, one, two, m), status::bad_argument);
    EXPECT_EQ(orthographic(one, two, two, one, one, two, m), status::bad_argument);
    EXPECT_EQ(orthographic(one, two, one, two, two, two, m), status::bad_argument);
    // A box 2^-16 wide needs 2 / width = 131072: beyond q16_16.
    EXPECT_EQ(orthographic(q16_16::from_raw(0), q16_16::from_raw(1), one, two, one, two, m), status::bad_argument);
    const mat4 id = identity4();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(m.m[r][c], id.m[r][c]);
}

TEST(GeometryProjection, BinaryAngles) {
    EXPECT_EQ(degrees(90), 16384);
    EXPECT_EQ(degrees(180), 32768);
    EXPECT_EQ(degrees(360), 0);
    EXPECT_EQ(degrees(60), 10923);
}
