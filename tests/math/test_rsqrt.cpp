// tests/math/test_rsqrt.cpp - rsqrt32: table entries, every line position, exhaustive 16-bit domains, random sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "measure.hpp"
#include "q3d/math/rsqrt.hpp"
#include "seed.hpp"

using namespace q3d;
using namespace q3d_test;

namespace {
// Asserted bound, in LSB of the mantissa m: the maximum over every uint32 (0.755, measured by
// q3d_math_report --exhaustive32 and by EveryLinePosition; docs/fixed-point.md), so no sweep can
// legitimately exceed it.
constexpr double rsqrt_bound = 0.755;

void report(const char* name, const error_stat& e) {
    std::printf("q3d-math: %s: %s\n", name, describe(e).c_str());
    ::testing::Test::RecordProperty(name, describe(e));
}
} // namespace

// Each line against the formula of rsqrt.hpp in double (within the rounding: a value within 10^-6 of
// a half may round either way on another libm).
TEST(Rsqrt, TableEntries) {
    for (int i = 0; i < 256; ++i) {
        const double h = i < 128 ? 1.0 / 128 : 1.0 / 64, ua = i < 128 ? 1 + i * h : 2 + (i - 128) * h;
        auto f = [](double u) { return 1048576.0 / std::sqrt(u); };
        const double s = (f(ua + h) - f(ua)) / h, ut = std::pow(-s / 524288.0, -2.0 / 3.0);
        const double excess = f(ua) + s * (ut - ua) - f(ut);
        const double a = f(ua) - excess / 2 - 0.5, b = -s * h;
        const std::uint32_t w = detail::rsqrt_lines[i];
        EXPECT_LE(std::fabs(double(w >> 12) - a), 0.5 + 1e-6) << i;
        EXPECT_LE(std::fabs(double(w & 0xFFFu) - b), 0.5 + 1e-6) << i;
    }
}

// Every uint32 in effect (measure.hpp: rsqrt_error_lines).
TEST(Rsqrt, EveryLinePosition) {
    const error_stat e = rsqrt_error_lines();
    report("rsqrt32 every line position", e);
    EXPECT_LE(e.max_err, rsqrt_bound);
}

TEST(Rsqrt, EvenPowersOfTwoExactAndRanges) {
    for (int b = 0; b < 32; b += 2) {
        const scaled_u16 r = rsqrt32(1u << b);
        EXPECT_EQ(std::ldexp(double(r.m), -r.shift), std::ldexp(1.0, -b / 2)) << b;
    }
    EXPECT_EQ(rsqrt32(0).m, rsqrt32(1).m);
    EXPECT_EQ(rsqrt32(0).shift, rsqrt32(1).shift);
    for (std::uint32_t x : {2u, 3u, 0xFFFFu, 0x10000u, 0x3FFFFFFFu, 0x40000000u, 0x7FFFFFFFu, 0xFFFFFFFFu}) {
        const scaled_u16 r = rsqrt32(x);
        EXPECT_GE(r.m, 32768u);
        EXPECT_LT(r.m, 65536u);
        EXPECT_GE(r.shift, 15);
        EXPECT_LE(r.shift, 31);
    }
}

TEST(Rsqrt, ExhaustiveSmallInputs) {
    const error_stat e = rsqrt_error_range(1, 1u << 17);
    report("rsqrt32 [1, 2^17]", e);
    EXPECT_LE(e.max_err, rsqrt_bound);
}

// Every 16-bit mantissa after the normalising shift (x = m << 16 covers both octaves).
TEST(Rsqrt, ExhaustiveMantissas) {
    const error_stat e = rsqrt_error_mantissas();
    report("rsqrt32 mantissas", e);
    EXPECT_LE(e.max_err, rsqrt_bound);
}

TEST(Rsqrt, RandomSweep) {
    const error_stat e = rsqrt_error_random(sweep_seed("Rsqrt.RandomSweep"), 1000000);
    report("rsqrt32 random", e);
    EXPECT_LE(e.max_err, rsqrt_bound);
}

namespace {
// rsqrt32 as it was before the CLZ-free shift for x >= 2^28 (shift from clz32 for every x): the
// fast path must give the same bits.
scaled_u16 rsqrt32_clz(std::uint32_t x) {
    x |= static_cast<std::uint32_t>(x == 0);
    const int k = clz32(x) & ~1;
    const std::uint32_t u = x << k;
    const std::uint32_t hi = u >> 31;
    const std::uint32_t t = u >> (7 + hi);
    const std::uint32_t w = detail::rsqrt_lines[((t >> 16) & 0x7Fu) | (hi << 7)];
    const std::uint32_t y = (w >> 12) - (((w & 0xFFFu) * (t & 0xFFFFu)) >> 16);
    std::uint32_t m = (y + 8u) >> 4;
    const std::uint32_t carry = m >> 16;
    m >>= carry;
    return {m, 31 - (k >> 1) - static_cast<int>(carry)};
}
void expect_same_rsqrt(std::uint32_t x) {
    const scaled_u16 a = rsqrt32(x), b = rsqrt32_clz(x);
    ASSERT_EQ(a.m, b.m) << x;
    ASSERT_EQ(a.shift, b.shift) << x;
}
} // namespace

// Bit identity with the CLZ formulation (the comparison shift runs on CPUs without CLZ; tested
// directly too): every x <= 2^17, every 16-bit mantissa in both octaves at
// each even shift around 2^28 and 2^30 (where the comparison picks the shift), and a random sweep.
TEST(Rsqrt, ComparisonShiftMatchesClz) {
    for (std::uint32_t x = 0; x <= (1u << 17); ++x) expect_same_rsqrt(x);
    for (std::uint32_t m = 0; m <= 0xFFFFu; ++m)
        for (int sh : {12, 13, 14, 15, 16})
            for (std::uint32_t low : {0u, 1u, (1u << sh) - 1u}) expect_same_rsqrt((m << sh) | low);
    for (std::uint64_t x = 1u << 28; x <= 0xFFFFFFFFu; x += 65537u)  // the CLZ-free shift itself
        ASSERT_EQ(detail::rsqrt_shift_top(std::uint32_t(x)), clz32(std::uint32_t(x)) & ~1) << x;
    for (std::uint32_t x : {1u << 28, (1u << 30) - 1u, 1u << 30, 0xFFFFFFFFu})
        ASSERT_EQ(detail::rsqrt_shift_top(x), clz32(x) & ~1) << x;
    std::uint64_t state = sweep_seed("Rsqrt.ComparisonShiftMatchesClz");
    for (int i = 0; i < 1000000; ++i) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        expect_same_rsqrt(static_cast<std::uint32_t>(state >> 32));
    }
}
