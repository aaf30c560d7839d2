// The 64-bit helpers of the geometry stage vs exact references.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "q3d/geometry/wide.hpp"
#include "geo_seed.hpp"

using namespace q3d;

TEST(GeometryWide, NormalizeWideWithinOneLsb) {
    const std::uint32_t seed = geo_test::seed("GeometryWide.NormalizeWide");
    std::mt19937_64 rng(seed);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const int shift = static_cast<int>(rng() % 62);
        const std::int64_t lim = std::int64_t(1) << shift;
        auto r = [&] { return static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(2 * lim)) - lim; };
        const std::int64_t v[3] = {r(), r(), r()};
        std::int32_t out[3]{};
        const bool ok = geo::normalize_wide(v[0], v[1], v[2], 14, out);
        if (v[0] == 0 && v[1] == 0 && v[2] == 0) {
            EXPECT_FALSE(ok);
            continue;
        }
        ASSERT_TRUE(ok);
        const double len = std::sqrt(double(v[0]) * double(v[0]) + double(v[1]) * double(v[1]) + double(v[2]) * double(v[2]));
        for (int k = 0; k < 3; ++k) {
            const double ref = double(v[k]) / len * 16384.0;
            worst = std::fmax(worst, std::fabs(ref - out[k]));
            ASSERT_LE(std::fabs(ref - out[k]), 1.0) << v[0] << " " << v[1] << " " << v[2] << " seed " << seed;
            ASSERT_LE(std::abs(out[k]), 16384);
        }
    }
    std::printf("normalize_wide q2_14: worst error %.3f LSB\n", worst);
}

TEST(GeometryWide, BitLengthCountsSignificantBits) {
    EXPECT_EQ(geo::bit_length(0), 0);
    for (int b = 0; b < 63; ++b) {
        const std::int64_t p = std::int64_t(1) << b;
        EXPECT_EQ(geo::bit_length(p), b + 1);
        EXPECT_EQ(geo::bit_length(-p), b + 1);
        EXPECT_EQ(geo::bit_length(p + (p - 1)), b + 1);
        if (b > 0) {
            EXPECT_EQ(geo::bit_length(p - 1), b);
        }
    }
    EXPECT_EQ(geo::bit_length(INT64_MAX), 63);
}

TEST(GeometryWide, SplitDepthRatioIsTheRoundedDivision) {
    const std::uint32_t seed = geo_test::seed("GeometryWide.DepthRatio");
    std::mt19937_64 rng(seed);
    const auto check = [](std::int32_t z, std::int32_t w) {
        ASSERT_EQ(geo::depth_ratio_split(z, w), round_half_up_div(std::int64_t(z) * 65535, std::int64_t(w)))
            << z << " / " << w;
    };
    for (std::int32_t w = 1; w <= 300; ++w)
        for (std::int32_t z = 0; z <= w; ++z) check(z, w);
    for (const std::int32_t w : {INT32_MAX, INT32_MAX - 1, 1 << 30, (1 << 30) + 1, 65535, 65536, 131071})
        for (const std::int32_t z : {0, 1, w / 2, w / 2 + 1, w - 1, w}) check(z, w);
    for (int i = 0; i < 1000000; ++i) {
        const std::int32_t w = 1 + static_cast<std::int32_t>(rng() % INT32_MAX);
        check(static_cast<std::int32_t>(rng() % (std::uint64_t(w) + 1)), w);
    }
}
