// transform_point vs double: one rounding, saturation instead of wrap-around; make_transform's order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "geo_seed.hpp"
#include "geo_support.hpp"
#include "q3d/geometry/transform.hpp"

using namespace q3d;
using namespace geo_test;

TEST(GeometryTransform, TransformPointRoundsOnce) {
    const std::uint32_t seed = geo_test::seed("GeometryTransform.TransformPointRoundsOnce");
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::int32_t> entry(-4 * 65536, 4 * 65536);
    std::uniform_int_distribution<int> p16(-32768, 32767);
    double worst = 0;
    for (int i = 0; i < 100000; ++i) {
        mat4 m{};
        for (auto& row : m.m)
            for (auto& e : row) e = q16_16::from_raw(entry(rng));
        const std::int16_t p[3] = {static_cast<std::int16_t>(p16(rng)), static_cast<std::int16_t>(p16(rng)),
                                   static_cast<std::int16_t>(p16(rng))};
        const vec4_16 r = transform_point(m, p);
        const std::int32_t got[4] = {r.x.raw(), r.y.raw(), r.z.raw(), r.w.raw()};
        for (int row = 0; row < 4; ++row) {
            // Exact in double: every term is below 2^53.
            const double ref = (double(m.m[row][0].raw()) * p[0] + double(m.m[row][1].raw()) * p[1] +
                                double(m.m[row][2].raw()) * p[2]) / 16384.0 + m.m[row][3].raw();
            worst = std::fmax(worst, std::fabs(got[row] - ref));
            ASSERT_LE(std::fabs(got[row] - ref), 0.5) << "seed " << seed;
        }
    }
    std::printf("transform_point: worst %.3f LSB\n", worst);
}

TEST(GeometryTransform, SaturatesInsteadOfWrapping) {
    mat4 m = identity4();
    m.m[0][0] = q16_16::from_int(30000);
    m.m[1][1] = q16_16::from_int(-30000);
    m.m[2][3] = q16_16::from_int(32000);
    m.m[2][2] = q16_16::from_int(1000);
    const std::int16_t p[3] = {16384, 16384, 16384};  // (1, 1, 1)
    const vec4_16 r = transform_point(m, p);
    EXPECT_EQ(r.x.raw(), 30000 * 65536);
    EXPECT_EQ(r.y.raw(), -30000 * 65536);
    EXPECT_EQ(r.z.raw(), INT32_MAX);  // 33000 does not fit: pinned, not wrapped
    EXPECT_EQ(r.w.raw(), 65536);
}

TEST(GeometryTransform, MeshScaleAndOrder) {
    // mvp = projection * view * model * scale: with view = translate(0, 0, -3) and model =
    // translate(1, 0, 0), the raw position 0.5 (scale 4 -> 2 units) lands at x = 3, z = -3.
    const std::int16_t pos[3] = {8192, 0, 0};
    const std::uint16_t idx[3] = {0, 0, 0};
    mesh me{};
    me.positions = pos;
    me.indices = idx;
    me.vertex_count = 1;
    me.triangle_count = 1;
    me.scale = q16_16::from_int(4);
    const draw_transform xf = make_transform(me, translation_matrix(v3(1, 0, 0)), translation_matrix(v3(0, 0, -3)),
                                             identity4());
    const vec4_16 p = transform_vertex(xf.model_view, me, 0);
    EXPECT_EQ(p.x.raw(), 3 * 65536);
    EXPECT_EQ(p.z.raw(), -3 * 65536);
    EXPECT_EQ(transform_vertex(xf.mvp, me, 0), p);
}

// The per-draw fast path: transform_vertex(m, mesh, i, true) where rows_are_small(m) is the same
// vertex as transform_vertex(m, mesh, i); rows_are_small is false past the limits (an entry of 32.0,
// a translation beyond 2^14 units).
TEST(GeometryTransform, SmallRowsPathIsTheSameVertex) {
    const std::uint32_t seed = geo_test::seed("GeometryTransform.SmallRows");
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::int32_t> entry(-(1 << 21), (1 << 21) - 1), trans(-(1 << 30), 1 << 30);
    std::uniform_int_distribution<int> p16(-32768, 32767);
    std::int16_t pos[3 * 64];
    for (auto& c : pos) c = static_cast<std::int16_t>(p16(rng));
    mesh me{};
    me.positions = pos;
    me.vertex_count = 64;
    for (int i = 0; i < 20000; ++i) {
        mat4 m{};
        for (auto& row : m.m) {
            for (int c = 0; c < 3; ++c) row[c] = q16_16::from_raw(i % 7 == 0 ? (c == 0 ? -(1 << 21) : (1 << 21) - 1) : entry(rng));
            row[3] = q16_16::from_raw(i % 5 == 0 ? (1 << 30) : trans(rng));
        }
        ASSERT_TRUE(rows_are_small(m));
        const std::uint32_t v = static_cast<std::uint32_t>(i % 64);
        ASSERT_EQ(transform_vertex(m, me, v, true), transform_vertex(m, me, v)) << "seed " << seed << " i " << i;
    }
    mat4 big{};
    big.m[2][1] = q16_16::from_raw(1 << 21);
    EXPECT_FALSE(rows_are_small(big));
    EXPECT_TRUE(rows_are_small(big, 2));
    mat4 far{};
    far.m[3][3] = q16_16::from_raw((1 << 30) + 1);
    EXPECT_FALSE(rows_are_small(far));
}
