// tests/math/test_vecmat.cpp - dot, cross, matrix products: exact rounding, no UB at the extremes.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "q3d/mat.hpp"
#include "q3d/vec.hpp"
#include "seed.hpp"

using namespace q3d;

namespace {
q16_16 r16(std::int32_t v) { return q16_16::from_raw(v); }
std::int64_t round16(__int128 s) { return static_cast<std::int64_t>((s + (1 << 15)) >> 16); }
std::int32_t wrap32(std::int64_t v) { return static_cast<std::int32_t>(static_cast<std::uint32_t>(v & 0xFFFFFFFF)); }
} // namespace

TEST(Vec, DotAndCrossRounding) {
    const vec3_16 a{r16(65536), r16(2 * 65536), r16(3 * 65536)}, b{r16(4 * 65536), r16(-5 * 65536), r16(6 * 65536)};
    EXPECT_EQ(dot(a, b).raw(), 12 * 65536);
    EXPECT_EQ(cross(a, b), (vec3_16{r16(27 * 65536), r16(6 * 65536), r16(-13 * 65536)}));
    const vec3_n x{q2_14::from_raw(16384), q2_14::from_raw(0), q2_14::from_raw(0)};
    const vec3_n y{q2_14::from_raw(0), q2_14::from_raw(16384), q2_14::from_raw(0)};
    EXPECT_EQ(cross(x, y).z.raw(), 16384);
    EXPECT_EQ(dot_raw32(x, x), 1 << 28);
}

TEST(Vec, ExtremesDoNotOverflow) {
    const vec3_16 m{q16_16::min(), q16_16::min(), q16_16::min()};
    // 3 * 2^62 does not fit int64: the documented modular sum, no UB (UBSan checks this in CI).
    const std::uint64_t s = 3 * (std::uint64_t(1) << 62);
    EXPECT_EQ(static_cast<std::uint64_t>(dot_exact(m, m)), s);
    const vec3_16 n{q16_16::max(), q16_16::min(), q16_16::max()};
    const vec3_16 c = cross(m, n);
    (void)c;
    const vec3_n big{q2_14::min(), q2_14::min(), q2_14::min()};
    EXPECT_EQ(static_cast<std::uint32_t>(dot_raw32(big, big)), 3u << 30);
}

TEST(Vec, DotRandomSweepAgainstInt128) {
    const std::uint64_t seed = q3d_test::sweep_seed("Vec.DotRandomSweep");
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 1000000; ++i) {
        std::int32_t r[6];
        for (auto& v : r) v = static_cast<std::int32_t>(static_cast<std::uint32_t>(rng())) >> (rng() % 18);
        const vec3_16 a{r16(r[0]), r16(r[1]), r16(r[2])}, b{r16(r[3]), r16(r[4]), r16(r[5])};
        const __int128 s = __int128(r[0]) * r[3] + __int128(r[1]) * r[4] + __int128(r[2]) * r[5];
        ASSERT_EQ(dot(a, b).raw(), wrap32(round16(s))) << "seed " << seed;
    }
}

TEST(Mat, IdentityAndComposition) {
    mat4 a = identity4();
    a.m[0][3] = q16_16::from_int(5);
    a.m[1][1] = q16_16::from_int(2);
    const vec4_16 p{q16_16::from_int(1), q16_16::from_int(1), q16_16::from_int(1), q16_16::one()};
    const vec4_16 q = a * p;
    EXPECT_EQ(q.x, q16_16::from_int(6));
    EXPECT_EQ(q.y, q16_16::from_int(2));
    EXPECT_EQ((identity4() * a).m[0][3], a.m[0][3]);
    const mat4 aa = a * a;
    EXPECT_EQ(aa.m[0][3], q16_16::from_int(10));
    EXPECT_EQ(aa.m[1][1], q16_16::from_int(4));
    const mat3 l = linear_part(a);
    EXPECT_EQ((identity3() * l).m[1][1], q16_16::from_int(2));
    EXPECT_EQ((l * vec3_16{q16_16::one(), q16_16::one(), q16_16::one()}).y, q16_16::from_int(2));
}

TEST(Mat, ExtremesWrapWithoutUB) {
    mat4 m{};
    for (auto& row : m.m)
        for (auto& e : row) e = q16_16::min();
    const mat4 p = m * m;  // each sum is 4 * 2^62 = 2^64: wraps to 0 modulo 2^64
    EXPECT_EQ(p.m[0][0].raw(), 0);
}
