// geometry/wide.hpp's isqrt62_newton and unit_fraction14_newton (flat shading's face normal): an
// estimate from rsqrt32 and an exact correction, against isqrt64 and the 64-bit rounded division
// (and the old digit loops, isqrt62_split and unit_fraction14_split), on boundary sets and seeded
// sweeps; the estimates' distance from the exact results is measured and held to the documented bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>

#include "geo_seed.hpp"
#include "q3d/geometry/wide.hpp"
#include "q3d/math/isqrt.hpp"
#include "q3d/math/recip.hpp"
#include "q3d/math/rsqrt.hpp"

using namespace q3d;

namespace {

constexpr std::uint64_t lo_end = std::uint64_t(1) << 58, hi_end = std::uint64_t(1) << 62;

scaled_u16 inverse_of(std::uint64_t s) { return rsqrt32(static_cast<std::uint32_t>(s >> 30)); }

// The range of exact - estimate seen, for the bounds the header states.
struct distances {
    std::int64_t root_lo = 0, root_hi = 0, fraction_lo = 0, fraction_hi = 0;
};

// s's root against isqrt64 and isqrt62_split, and fractions n / root (boundary n and the n beside a
// rounding tie) against the 64-bit rounded division.
void check(std::uint64_t s, distances& seen, std::mt19937_64& rng) {
    const scaled_u16 inv = inverse_of(s);
    const std::uint32_t root = isqrt64(s);
    const std::uint32_t got = geo::isqrt62_newton(s, inv);
    ASSERT_EQ(got, root) << "s " << s;
    ASSERT_EQ(got, geo::isqrt62_split(s)) << "s " << s;
    const std::int64_t dr = std::int64_t(root) - geo::detail::isqrt62_estimate(s, inv);
    seen.root_lo = std::min(seen.root_lo, dr);
    seen.root_hi = std::max(seen.root_hi, dr);
    const std::uint32_t d = root;
    const auto frac_ok = [&](std::uint32_t n) {
        if (n > d) return;
        const std::uint32_t want = static_cast<std::uint32_t>(div_round_s64(std::int64_t(n) << 14, d));
        ASSERT_EQ(geo::unit_fraction14_newton(n, d, inv), want) << n << " / " << d;
        ASSERT_EQ(geo::unit_fraction14_split(n, d), want) << n << " / " << d;
        const std::int64_t df = std::int64_t(want) - geo::detail::unit_fraction14_estimate(n, inv);
        seen.fraction_lo = std::min(seen.fraction_lo, df);
        seen.fraction_hi = std::max(seen.fraction_hi, df);
    };
    for (const std::uint32_t n : {0u, 1u, d / 3, d / 2 - 1, d / 2, d / 2 + 1, d - 1, d}) frac_ok(n);
    // n * 2^15 next to an odd multiple (2k + 1) d: the quotient's tie k + 1/2 and its neighbours.
    for (int i = 0; i < 4; ++i) {
        const std::uint64_t k = rng() % 16384, tie = (2 * k + 1) * d;
        const std::uint32_t n = static_cast<std::uint32_t>(tie >> 15);
        for (const std::uint32_t m : {n - 1, n, n + 1, n + 2}) frac_ok(m);
        frac_ok(static_cast<std::uint32_t>(rng() % (std::uint64_t(d) + 1)));
    }
}

TEST(GeometryWideNewton, SquareRootAndFractionAreExact) {
    const std::uint32_t seed = geo_test::seed("GeometryWideNewton.Exact");
    std::mt19937_64 rng(seed);
    distances seen;
    const auto run = [&](std::uint64_t s) {
        if (s < lo_end || s >= hi_end) return;
        check(s, seen, rng);
    };
    // Squares of every root from 2^29 to 2^31 in bit steps and beside them, the range's ends.
    for (int b = 29; b <= 31; ++b)
        for (const std::int64_t dr : {-2, -1, 0, 1, 2}) {
            const std::uint64_t r = static_cast<std::uint64_t>((std::int64_t(1) << b) + dr);
            for (const std::uint64_t s : {r * r - 1, r * r, r * r + 1, r * r + 2 * r, r * r + 2 * r + 1}) run(s);
        }
    run(lo_end);
    run(hi_end - 1);
    run(std::uint64_t(3) << 60);  // the largest face sum, three components of 2^30
    for (int i = 0; i < 1000000 && !HasFatalFailure(); ++i) {
        // A root in [2^29, 2^31) and a point between its square and the next one's, or any s.
        const std::uint64_t r = (std::uint64_t(1) << 29) + rng() % ((std::uint64_t(3) << 29));
        const std::uint64_t s = i % 2 ? r * r + rng() % (2 * r + 1) : lo_end + rng() % (hi_end - lo_end);
        run(s);
    }
    if (HasFatalFailure()) std::printf("seed %u\n", seed);
    std::printf("exact - estimate: root %lld..%lld (bound -1..3), fraction %lld..%lld (bound 0..1); seed %u\n",
                static_cast<long long>(seen.root_lo), static_cast<long long>(seen.root_hi),
                static_cast<long long>(seen.fraction_lo), static_cast<long long>(seen.fraction_hi), seed);
    EXPECT_GE(seen.root_lo, -1);
    EXPECT_LE(seen.root_hi, 3);
    EXPECT_GE(seen.fraction_lo, 0);
    EXPECT_LE(seen.fraction_hi, 1);
}

// The exact products the corrections use, on their whole ranges' boundaries and a sweep.
TEST(GeometryWideNewton, SplitProductsAreExact) {
    const std::uint32_t seed = geo_test::seed("GeometryWideNewton.Products");
    std::mt19937_64 rng(seed);
    const auto ok = [](std::uint32_t a, std::uint32_t b) {
        ASSERT_EQ(geo::square_split(a), std::uint64_t(a) * a) << a;
        ASSERT_EQ(geo::mul_u32_u16_split(a, b & 0xFFFFu), std::uint64_t(a) * (b & 0xFFFFu)) << a << " " << b;
        ASSERT_EQ(geo::mul_hi16_u32(a, b & 0xFFFFu), static_cast<std::uint32_t>((std::uint64_t(a) * (b & 0xFFFFu)) >> 16))
            << a << " " << b;
    };
    for (const std::uint32_t a : {0u, 1u, 0xFFFFu, 0x10000u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu})
        for (const std::uint32_t b : {0u, 1u, 0x7FFFu, 0x8000u, 0xFFFFu}) ok(a, b);
    for (int i = 0; i < 1000000 && !HasFatalFailure(); ++i) ok(static_cast<std::uint32_t>(rng()), static_cast<std::uint32_t>(rng()));
    if (HasFatalFailure()) std::printf("seed %u\n", seed);
}

} // namespace
