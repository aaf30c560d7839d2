// Coverage against the independent reference (raster_support.hpp): the Direct3D worked example,
// seeded random triangles of sizes 2^0..2^10 pixels for every sub_bits, subpixel shifts around pixel
// centres, and culling by winding.
#include <gtest/gtest.h>

#include <random>

#include "coverage_check.hpp"

using namespace raster_test;
using q3d::rect;

namespace {

pt px(int sub_bits, std::int64_t x, std::int64_t y) { return {x << sub_bits, y << sub_bits}; }

TEST(RasterCoverage, Direct3DTopLeftExample) {
    for (int n = 4; n <= 8; ++n) {
        const rect clip{0, 0, 8, 8};
        const coverage_result upper = compare_coverage(px(n, 0, 0), px(n, 5, 0), px(n, 5, 5), n, clip);
        EXPECT_EQ(upper.covered, 15);
        EXPECT_EQ(upper.mismatches, 0);
        const coverage_result lower = compare_coverage(px(n, 0, 5), px(n, 0, 0), px(n, 5, 5), n, clip);
        EXPECT_EQ(lower.covered, 10);
        EXPECT_EQ(lower.mismatches, 0);
    }
}

TEST(RasterCoverage, ReferenceAgreesWithDirect3DExample) {
    // The reference itself, checked on the published figures.
    int upper = 0, lower = 0;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            upper += ref_covered(px(4, 0, 0), px(4, 5, 0), px(4, 5, 5), 4, x, y);
            lower += ref_covered(px(4, 0, 5), px(4, 0, 0), px(4, 5, 5), 4, x, y);
        }
    EXPECT_EQ(upper, 15);
    EXPECT_EQ(lower, 10);
}

TEST(RasterCoverage, RandomTrianglesAllSizesAllSubBits) {
    std::mt19937 rng(seed("RasterCoverage.RandomTriangles"));
    const rect clip{-3, -2, 189, 131};  // also tests clipping: big triangles leave it
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t s = std::int64_t(1) << n;
        for (int k = 0; k <= 10; ++k) {
            const std::int64_t size = (std::int64_t(1) << k) * s;
            const int count = k <= 6 ? 60 : 12;
            std::uniform_int_distribution<std::int64_t> centre_x(-20 * s, 210 * s), centre_y(-20 * s, 150 * s);
            std::uniform_int_distribution<std::int64_t> off(-size / 2, size / 2);
            for (int i = 0; i < count; ++i) {
                const std::int64_t cx = centre_x(rng), cy = centre_y(rng);
                const pt a{cx + off(rng), cy + off(rng)}, b{cx + off(rng), cy + off(rng)}, c{cx + off(rng), cy + off(rng)};
                const coverage_result r = compare_coverage(a, b, c, n, clip);
                ASSERT_EQ(r.mismatches, 0) << describe(a, b, c, n);
                ASSERT_TRUE(r.order_ok) << describe(a, b, c, n);
            }
        }
    }
}

TEST(RasterCoverage, SubpixelShiftsAroundPixelCentres) {
    // Vertices on and next to pixel centres and pixel corners: the ties the top-left rule decides.
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t s = std::int64_t(1) << n, h = s / 2;
        const rect clip{0, 0, 12, 12};
        for (std::int64_t dx = -2; dx <= 2; ++dx)
            for (std::int64_t dy = -2; dy <= 2; ++dy) {
                const pt shapes[][3] = {
                    {{2 * s + h + dx, 1 * s + h + dy}, {9 * s + h, 1 * s + h}, {2 * s + h, 8 * s + h}},
                    {{1 * s + dx, 1 * s + dy}, {7 * s, 1 * s}, {7 * s, 7 * s}},
                    {{3 * s + h, 2 * s + h + dy}, {3 * s + h + dx, 9 * s + h}, {10 * s + h, 9 * s + h}},
                    {{5 * s + h + dx, 0 + dy}, {11 * s, 6 * s + h}, {0, 11 * s + h}},
                };
                for (const auto& t : shapes) {
                    const coverage_result r = compare_coverage(t[0], t[1], t[2], n, clip);
                    EXPECT_EQ(r.mismatches, 0) << describe(t[0], t[1], t[2], n);
                    EXPECT_TRUE(r.order_ok);
                }
            }
    }
}

TEST(RasterCoverage, CullingFollowsWinding) {
    // (0,0) (0,5) (5,5) px is counter-clockwise on the glass (y down): area2 < 0, front-facing.
    const pt a = px(4, 0, 0), b = px(4, 0, 5), c = px(4, 5, 5);
    const rect clip{0, 0, 8, 8};
    EXPECT_GT(compare_coverage(a, b, c, 4, clip, q3d::cull_mode::back).covered, 0);
    EXPECT_EQ(compare_coverage(a, b, c, 4, clip, q3d::cull_mode::front).covered, 0);
    EXPECT_EQ(compare_coverage(a, c, b, 4, clip, q3d::cull_mode::back).covered, 0);
    EXPECT_GT(compare_coverage(a, c, b, 4, clip, q3d::cull_mode::front).covered, 0);
    EXPECT_LT(q3d::triangle_area2(sv(a.x, a.y), sv(b.x, b.y), sv(c.x, c.y)), 0);
}

} // namespace
