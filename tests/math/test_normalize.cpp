// tests/math/test_normalize.cpp - normalize_n (per pixel) and normalize / normalize_16 (setup).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>

#include "measure.hpp"
#include "q3d/math/normalize.hpp"
#include "seed.hpp"

using namespace q3d;
using namespace q3d_test;

namespace {
// Bounds per component in q2_14 LSB against double. Deterministic sets: the measured maxima
// (0.705 for [-24, 24]^3, 0.685 for the axes set; docs/fixed-point.md) so a regression shows.
// Random sweeps: the analytic bound 0.88 (rsqrt32's 0.755 LSB of m, i.e. 2^-15.40 relative over
// every uint32, times 16384, plus the final rounding's 0.5); the sweeps measure ~0.75.
constexpr double normalize_n_small_bound = 0.71, normalize_n_axes_bound = 0.69, normalize_n_bound = 0.88;

void report(const char* name, const error_stat& e) {
    std::printf("q3d-math: %s: %s\n", name, describe(e).c_str());
    ::testing::Test::RecordProperty(name, describe(e));
}
} // namespace

TEST(NormalizeN, ZeroGivesDefault) {
    EXPECT_EQ(normalize_n(0, 0, 0), normal_default);
    EXPECT_EQ(normalize_n(0, 0, 0).z.raw(), 16384);
}

TEST(NormalizeN, TinyVectorsKeepTheirDirection) {
    EXPECT_EQ(normalize_n(1, 0, 0), (vec3_n{q2_14::from_raw(16384), q2_14::from_raw(0), q2_14::from_raw(0)}));
    EXPECT_EQ(normalize_n(0, -1, 0), (vec3_n{q2_14::from_raw(0), q2_14::from_raw(-16384), q2_14::from_raw(0)}));
    const vec3_n d = normalize_n(1, 1, 1);  // 16384 / sqrt(3) = 9459.2
    EXPECT_EQ(d.x.raw(), 9459);
    EXPECT_EQ(d.y.raw(), 9459);
    EXPECT_EQ(d.z.raw(), 9459);
}

TEST(NormalizeN, OutOfRangeInputsAreSaturatedWithoutUB) {
    const vec3_n a = normalize_n(INT32_MIN, 0, 0);
    EXPECT_EQ(a.x.raw(), -16384);
    const vec3_n b = normalize_n(INT32_MAX, INT32_MAX, INT32_MAX);
    EXPECT_EQ(b.x.raw(), 9459);
    const vec3_n c = normalize_n(-32768, 32768, 0);  // saturated to +-32767
    EXPECT_EQ(c.x.raw(), -c.y.raw());
}

TEST(NormalizeN, AllSmallVectors) {
    const error_stat e = normalize_n_error_cube(20);
    report("normalize_n [-20, 20]^3", e);
    EXPECT_LE(e.max_err, normalize_n_small_bound);
    EXPECT_LE(e.max_int_err, 1);
}

TEST(NormalizeN, AxesAndDiagonalsEveryLength) {
    const error_stat e = normalize_n_error_axes();
    report("normalize_n axes", e);
    EXPECT_LE(e.max_err, normalize_n_axes_bound);
    for (std::int32_t c = 1; c <= 32767; ++c) {
        ASSERT_EQ(normalize_n(c, 0, 0).x.raw(), 16384) << c;
        ASSERT_EQ(normalize_n(0, 0, -c).z.raw(), -16384) << c;
    }
}

TEST(NormalizeN, RandomSweep) {
    const error_stat e = normalize_n_error_random(sweep_seed("NormalizeN.RandomSweep"), 1000000);
    report("normalize_n random", e);
    EXPECT_LE(e.max_err, normalize_n_bound);
    EXPECT_LE(e.max_int_err, 1);
}

TEST(NormalizeSetup, ZeroAndExtremes) {
    const vec3_16 zero{};
    EXPECT_EQ(normalize(zero), normal_default);
    EXPECT_EQ(normalize_16(zero).z, q16_16::one());
    const vec3_16 m{q16_16::min(), q16_16::min(), q16_16::min()};
    EXPECT_EQ(normalize(m).x.raw(), -9459);
    const vec3_16 x{q16_16::from_raw(1), q16_16::from_raw(0), q16_16::from_raw(0)};
    EXPECT_EQ(normalize(x).x.raw(), 16384);
    EXPECT_EQ(normalize_16(x).x.raw(), 65536);
}

TEST(NormalizeSetup, RandomSweep) {
    const std::uint64_t seed = sweep_seed("NormalizeSetup.RandomSweep");
    const error_stat a = normalize_setup_error(seed, 1000000, false), b = normalize_setup_error(seed, 300000, true);
    report("normalize random", a);
    report("normalize_16 random", b);
    EXPECT_LE(a.max_err, 0.5 + 1e-3);
    EXPECT_LE(b.max_err, 0.5 + 1e-3);
}

namespace {
// unit_component as it was before the clamp was dropped (the clamp to [-16384, 16384] of its result).
std::int32_t unit_component_clamped(std::int32_t c, scaled_u16 r) {
    const std::int32_t p = c * static_cast<std::int32_t>(r.m);
    return clamp_i32(((p >> (r.shift - 15)) + 1) >> 1, -16384, 16384);
}
void expect_no_clamp(std::int32_t x, std::int32_t y, std::int32_t z) {
    const std::uint32_t s = static_cast<std::uint32_t>(x * x) + static_cast<std::uint32_t>(y * y) +
                            static_cast<std::uint32_t>(z * z);
    if (s == 0) return;
    const scaled_u16 r = rsqrt32(s);
    const detail::unit_i32 u = detail::normalize_n_i32(x, y, z);
    ASSERT_EQ(u.x, unit_component_clamped(x, r)) << x << " " << y << " " << z;
    ASSERT_EQ(u.y, unit_component_clamped(y, r)) << x << " " << y << " " << z;
    ASSERT_EQ(u.z, unit_component_clamped(z, r)) << x << " " << y << " " << z;
}
} // namespace

// The per-pixel unit_component has no clamp: rsqrt32's bound (< 2^-15.40 relative, every uint32) keeps
// |c| * 2^14 / |v| below 16384.38 before rounding. Every 16-bit component on an axis (the largest a
// component gets: S = c^2) and next to one, and a seeded sweep, give the clamped form's bits.
TEST(NormalizeN, ComponentNeedsNoClamp) {
    for (std::int32_t c = -32767; c <= 32767; ++c) {
        expect_no_clamp(c, 0, 0);
        expect_no_clamp(0, c, 1);
        expect_no_clamp(-1, 1, c);
        expect_no_clamp(c, c, c);
    }
    std::uint64_t state = sweep_seed("NormalizeN.ComponentNeedsNoClamp");
    auto next = [&state] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<std::int32_t>((state >> 33) % 65535u) - 32767;
    };
    for (int i = 0; i < 1000000; ++i) expect_no_clamp(next(), next(), next() >> (i & 15));
}
