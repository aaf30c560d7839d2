// Flat shading's face normal (shade/flat.hpp): face_cross and face_unit_normal, the 32-bit forms,
// against the 64-bit computations (face_cross_wide: the cross product in int64 with the halvings,
// then math/normalize.hpp's normalize): equal on boundary sets and a seeded sweep.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>

#include "geo_seed.hpp"
#include "q3d/math/normalize.hpp"
#include "q3d/geometry/transform.hpp"
#include "q3d/shade/flat.hpp"

using namespace q3d;

namespace {

void same_normal(const std::int32_t n[3]) {
    const vec3_n a = shade::face_unit_normal(n);
    const vec3_n b = normalize(vec3_16{q16_16::from_raw(n[0]), q16_16::from_raw(n[1]), q16_16::from_raw(n[2])});
    ASSERT_EQ(a.x.raw(), b.x.raw()) << n[0] << " " << n[1] << " " << n[2];
    ASSERT_EQ(a.y.raw(), b.y.raw()) << n[0] << " " << n[1] << " " << n[2];
    ASSERT_EQ(a.z.raw(), b.z.raw()) << n[0] << " " << n[1] << " " << n[2];
}

TEST(GeometryFlatNormal, UnitNormalEqualsNormalize) {
    const std::uint32_t seed = geo_test::seed("GeometryFlatNormal.UnitNormal");
    std::mt19937_64 rng(seed);
    const std::int32_t edges[] = {INT32_MIN, INT32_MIN + 1, -(1 << 30), -(1 << 29), -65536, -3, -1, 0, 1, 2, 3, 7,
                                  65535, (1 << 29) - 1, 1 << 29, (1 << 30) - 1, 1 << 30, INT32_MAX};
    for (const std::int32_t x : edges)
        for (const std::int32_t y : edges)
            for (const std::int32_t z : {0, 1, -5, x}) {
                const std::int32_t n[3] = {x, y, z};
                same_normal(n);
            }
    for (int i = 0; i < 1000000; ++i) {
        const auto r = [&] { return static_cast<std::int32_t>(static_cast<std::int64_t>(rng()) >> (32 + rng() % 32)); };
        const std::int32_t n[3] = {r(), r(), r()};
        same_normal(n);
        if (HasFatalFailure()) {
            std::printf("seed %u\n", seed);
            return;
        }
    }
}

TEST(GeometryFlatNormal, CrossProductEqualsTheWideOne) {
    const std::uint32_t seed = geo_test::seed("GeometryFlatNormal.Cross");
    std::mt19937_64 rng(seed);
    const auto same = [](const vec3_16& a, const vec3_16& b, const vec3_16& c) {
        std::int32_t x[3], y[3];
        shade::face_cross(a, b, c, x);
        shade::detail::face_cross_wide(a, b, c, y);  // the 64-bit definition
        for (int k = 0; k < 3; ++k) ASSERT_EQ(x[k], y[k]) << k;
    };
    const auto q = [](std::int32_t v) { return q16_16::from_raw(v); };
    // Edges at the 32-bit path's limit (32767) and just beyond, and saturated vertices.
    for (const std::int32_t d : {-32768, -32767, -1, 0, 1, 32766, 32767, 32768})
        for (const std::int32_t e : {-32768, -32767, 0, 32767, 32768}) {
            const vec3_16 a{q(100), q(-200), q(300)};
            same(a, {q(100 + d), q(-200 + e), q(300 + d)}, {q(100 + e), q(-200 - d), q(300 - e)});
        }
    same({q(INT32_MIN), q(INT32_MAX), q(0)}, {q(INT32_MAX), q(INT32_MIN), q(1)}, {q(0), q(0), q(INT32_MAX)});
    for (int i = 0; i < 1000000; ++i) {
        const int bits = 1 + static_cast<int>(rng() % 32);
        const auto r = [&] { return static_cast<std::int32_t>(static_cast<std::int64_t>(rng()) >> (64 - bits)); };
        const vec3_16 a{q(r()), q(r()), q(r())};
        const auto near = [&](q16_16 base) {
            const std::int64_t v = std::int64_t(base.raw()) + (r() >> (rng() % 32));
            return q(static_cast<std::int32_t>(v < INT32_MIN ? INT32_MIN : (v > INT32_MAX ? INT32_MAX : v)));
        };
        same(a, {near(a.x), near(a.y), near(a.z)}, {near(a.x), near(a.y), near(a.z)});
        if (HasFatalFailure()) {
            std::printf("seed %u\n", seed);
            return;
        }
    }
}

// face_positions against transform_point_xyz: matrices with small rows (the inline path), with one
// entry or translation just past the limit (the fallback), and random ones of every magnitude.
TEST(GeometryFlatNormal, FacePositionsAreTransformPointXyz) {
    const std::uint32_t seed = geo_test::seed("GeometryFlatNormal.FacePositions");
    std::mt19937_64 rng(seed);
    std::int16_t pos[9];
    const mesh m = [&] {
        mesh me{};
        me.positions = pos;
        me.vertex_count = 3;
        return me;
    }();
    for (int i = 0; i < 200000; ++i) {
        mat4 mv{};
        const int kind = i % 4;  // 0, 1: small rows; 2: one entry at the limit; 3: any magnitude
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) {
                const std::int64_t any = static_cast<std::int64_t>(rng()) >> (32 + rng() % 32);
                const std::int32_t small = static_cast<std::int32_t>(rng() % (1u << 22)) - (1 << 21);
                const std::int32_t trans = static_cast<std::int32_t>(rng() % (1u << 31)) - (1 << 30);
                std::int32_t v = kind == 3 ? static_cast<std::int32_t>(any) : (c == 3 ? trans : small);
                if (kind == 1) v >>= rng() % 20;
                mv.m[r][c] = q16_16::from_raw(v);
            }
        if (kind == 2) {
            const int r = static_cast<int>(rng() % 3), c = static_cast<int>(rng() % 4);
            const std::int32_t lim = c == 3 ? (1 << 30) : (1 << 21);
            mv.m[r][c] = q16_16::from_raw(rng() % 2 ? lim + static_cast<std::int32_t>(rng() % 2) : -lim - static_cast<std::int32_t>(rng() % 2));
        }
        for (std::int16_t& p : pos) p = static_cast<std::int16_t>(rng());
        const shade::face_corners f = shade::face_positions(m, mv, 0, 1, 2);
        const vec3_16 got[3] = {f.a, f.b, f.c};
        for (int v = 0; v < 3; ++v) {
            const vec3_16 want = transform_point_xyz(mv, pos + 3 * v);
            ASSERT_EQ(got[v].x.raw(), want.x.raw()) << "seed " << seed << " i " << i;
            ASSERT_EQ(got[v].y.raw(), want.y.raw()) << "seed " << seed << " i " << i;
            ASSERT_EQ(got[v].z.raw(), want.z.raw()) << "seed " << seed << " i " << i;
        }
    }
}

} // namespace
