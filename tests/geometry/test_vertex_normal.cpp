// The per-vertex normalisation of shade/vertex.hpp (unit_normal: rsqrt32, 32x16-bit products) against
// the exact unit vector in double: within 1 LSB per component; the measured worst is printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "geo_seed.hpp"
#include "q3d/shade/vertex.hpp"

using namespace q3d;

namespace {

double worst_error(const std::int64_t v[3], double worst) {
    const vec3_n n = shade::unit_normal(v[0], v[1], v[2]);
    const double len = std::sqrt(double(v[0]) * double(v[0]) + double(v[1]) * double(v[1]) + double(v[2]) * double(v[2]));
    const double got[3] = {double(n.x.raw()), double(n.y.raw()), double(n.z.raw())};
    for (int k = 0; k < 3; ++k) {
        const double ref = double(v[k]) / len * 16384.0;
        const double e = std::fabs(got[k] - ref);
        EXPECT_LE(std::fabs(got[k] - std::floor(ref + 0.5)), 1.0) << v[0] << " " << v[1] << " " << v[2];
        worst = e > worst ? e : worst;
    }
    return worst;
}

TEST(GeometryVertexNormal, UnitNormalWithinOneLsb) {
    const std::uint32_t seed = geo_test::seed("GeometryVertexNormal.UnitNormal");
    std::mt19937_64 rng(seed);
    double worst = 0;
    for (int i = 0; i < 1000000; ++i) {
        const int shift = 1 + static_cast<int>(rng() % 50);  // |c| < 2^50 covers the 2^49 matrix products
        const std::int64_t lim = std::int64_t(1) << shift;
        auto r = [&] { return static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(2 * lim)) - lim; };
        const std::int64_t v[3] = {r(), r(), r()};
        if (v[0] == 0 && v[1] == 0 && v[2] == 0) continue;
        worst = worst_error(v, worst);
    }
    const std::int64_t edges[][3] = {{1, 0, 0}, {0, -1, 0}, {0, 0, std::int64_t(1) << 49}, {-(std::int64_t(1) << 49), 1, 1},
                                     {1, 1, 1}, {-3, 5, 7}, {std::int64_t(1) << 40, std::int64_t(1) << 40, -(std::int64_t(1) << 40)}};
    for (const auto& v : edges) worst = worst_error(v, worst);
    std::printf("unit_normal worst error %.3f LSB (seed %u)\n", worst, seed);
    EXPECT_LE(worst, 0.88);  // the analytic bound (shade/vertex.hpp)
    const vec3_n zero = shade::unit_normal(0, 0, 0);
    EXPECT_EQ(zero.z.raw(), normal_default.z.raw());
}

// unit_normal's arithmetic in 64 bits (its form before the 32-bit split): the reference it must equal.
vec3_n unit_normal_wide(const std::int64_t in[3]) {
    int bits = 0;
    for (int i = 0; i < 3; ++i) bits = geo::bit_length(in[i]) > bits ? geo::bit_length(in[i]) : bits;
    if (bits == 0) return normal_default;
    std::int64_t c[3]{};
    std::uint64_t len2 = 0;
    for (int i = 0; i < 3; ++i) {
        c[i] = bits > 30 ? in[i] >> (bits - 30) : in[i] * (std::int64_t(1) << (30 - bits));
        len2 += static_cast<std::uint64_t>(c[i] * c[i]);
    }
    const scaled_u16 r = rsqrt32(static_cast<std::uint32_t>(len2 >> 30));
    const int sh = r.shift + 1;
    std::int16_t out[3]{};
    for (int i = 0; i < 3; ++i) {
        const std::int64_t v = (c[i] * std::int64_t(r.m) + (std::int64_t(1) << (sh - 1))) >> sh;
        out[i] = static_cast<std::int16_t>(v < -16384 ? -16384 : (v > 16384 ? 16384 : v));
    }
    return {q2_14::from_raw(out[0]), q2_14::from_raw(out[1]), q2_14::from_raw(out[2])};
}

TEST(GeometryVertexNormal, UnitNormalEqualsTheWideForm) {
    const std::uint32_t seed = geo_test::seed("GeometryVertexNormal.UnitNormalWide");
    std::mt19937_64 rng(seed);
    const auto same = [](const std::int64_t v[3]) {
        const vec3_n a = shade::unit_normal(v[0], v[1], v[2]), b = unit_normal_wide(v);
        ASSERT_EQ(a.x.raw(), b.x.raw()) << v[0] << " " << v[1] << " " << v[2];
        ASSERT_EQ(a.y.raw(), b.y.raw()) << v[0] << " " << v[1] << " " << v[2];
        ASSERT_EQ(a.z.raw(), b.z.raw()) << v[0] << " " << v[1] << " " << v[2];
    };
    const std::int64_t big = (std::int64_t(1) << 62) - 1;
    const std::int64_t edges[] = {-big, -(std::int64_t(1) << 49), -(std::int64_t(1) << 30), -(1 << 29), -65536, -1, 0,
                                  1, 2, 3, 65535, (1 << 29) - 1, 1 << 29, (std::int64_t(1) << 30) - 1,
                                  std::int64_t(1) << 30, std::int64_t(1) << 32, (std::int64_t(1) << 49) + 1, big};
    for (const std::int64_t a : edges)
        for (const std::int64_t b : edges)
            for (const std::int64_t c : {std::int64_t(0), std::int64_t(1), std::int64_t(-7), a}) {
                const std::int64_t v[3] = {a, b, c};
                same(v);
            }
    for (int i = 0; i < 1000000; ++i) {
        const int shift = 1 + static_cast<int>(rng() % 61);
        const std::int64_t lim = std::int64_t(1) << shift;
        auto r = [&] { return static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(2 * lim)) - lim; };
        const std::int64_t v[3] = {r(), r(), r() >> (rng() % 64)};
        same(v);
        if (HasFatalFailure()) {
            std::printf("seed %u\n", seed);
            return;
        }
    }
}

} // namespace

