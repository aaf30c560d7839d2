// tests/scene/test_lod.cpp - q3d/lod.hpp: the level-of-detail rule and the projected size.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "q3d/lod.hpp"

namespace {

using q3d::pick_lod;
using q3d::projected_diameter_px;
using q3d::q16_16;

static_assert(pick_lod(240, 240, 3) == 0);
static_assert(pick_lod(120, 240, 3) == 1);
static_assert(pick_lod(60, 240, 3) == 2);

TEST(Lod, LevelChangesAtEachHalvingOfTheDiameter) {
    for (std::uint32_t d : {241u, 240u, 200u, 121u}) EXPECT_EQ(pick_lod(d, 240, 4), 0u) << d;
    for (std::uint32_t d : {120u, 61u}) EXPECT_EQ(pick_lod(d, 240, 4), 1u) << d;
    for (std::uint32_t d : {60u, 31u}) EXPECT_EQ(pick_lod(d, 240, 4), 2u) << d;
    for (std::uint32_t d : {30u, 10u, 1u, 0u}) EXPECT_EQ(pick_lod(d, 240, 4), 3u) << d;
}

TEST(Lod, MatchesFloorLog2OfTheRatio) {
    for (std::uint32_t full : {1u, 7u, 240u, 320u, 4096u})
        for (std::uint32_t d = 1; d <= 2 * full; ++d) {
            const double k = std::floor(std::log2(double(full) / d) + 1e-12);
            const std::uint32_t want = k < 0 ? 0 : (k > 5 ? 5 : static_cast<std::uint32_t>(k));
            ASSERT_EQ(pick_lod(d, full, 6), want) << d << " of " << full;
        }
}

TEST(Lod, EdgeInputs) {
    EXPECT_EQ(pick_lod(0, 240, 0), 0u);
    EXPECT_EQ(pick_lod(0, 240, 1), 0u);
    EXPECT_EQ(pick_lod(5, 0, 8), 0u);
    EXPECT_EQ(pick_lod(0, 0xFFFFFFFFu, 64), 31u);  // the shift count stays below 32
    EXPECT_EQ(pick_lod(1, 0xFFFFFFFFu, 64), 31u);
    EXPECT_EQ(pick_lod(0xFFFFFFFFu, 0xFFFFFFFFu, 64), 0u);
}

TEST(Lod, ProjectedDiameterWithinItsBound) {
    const q16_16 cot = q16_16::from_raw(static_cast<std::int32_t>(std::lround(65536.0 / std::tan(20.0 * M_PI / 180))));
    for (double depth : {1.5, 2.0, 3.0, 10.0, 100.0})
        for (std::uint32_t h : {1u, 240u, 4096u}) {
            const q16_16 r = q16_16::one();
            const q16_16 z = q16_16::from_raw(static_cast<std::int32_t>(depth * 65536));
            const double exact = double(cot.raw()) / 65536 * h / depth;
            const std::uint32_t got = projected_diameter_px(r, z, cot, h);
            EXPECT_LE(double(got), exact) << depth << " " << h;
            EXPECT_GE(double(got), exact - 1 - double(h) / z.raw()) << depth << " " << h;
        }
}

TEST(Lod, ProjectedDiameterEdgeInputs) {
    const q16_16 one = q16_16::one();
    EXPECT_EQ(projected_diameter_px(one, one, one, 240), 0xFFFFFFFFu);  // the eye on the sphere
    EXPECT_EQ(projected_diameter_px(q16_16::from_raw(0), one, one, 240), 0u);
    EXPECT_EQ(projected_diameter_px(one, q16_16::from_int(2), q16_16::from_raw(-1), 240), 0u);
    const q16_16 big = q16_16::max();
    // The largest inputs: no overflow, the height clamped to 65535.
    EXPECT_EQ(projected_diameter_px(q16_16::from_raw(big.raw() - 1), big, big, 0xFFFFFFFFu), 2147450878u);
}

} // namespace
