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
