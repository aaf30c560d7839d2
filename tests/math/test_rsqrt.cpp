// tests/math/test_rsqrt.cpp - rsqrt32: table entries, exhaustive 16-bit domains, random sweep.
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
// Asserted bound, in LSB of the mantissa m: the maximum over every uint32 (0.874, measured by
// q3d_math_report --exhaustive32; docs/fixed-point.md), so no sweep can legitimately exceed it.
constexpr double rsqrt_bound = 0.875;

void report(const char* name, const error_stat& e) {
    std::printf("q3d-math: %s: %s\n", name, describe(e).c_str());
    ::testing::Test::RecordProperty(name, describe(e));
}
} // namespace

TEST(Rsqrt, TableEntries) {
    for (int i = 0; i < 256; ++i) {
        const double u = i < 128 ? 1.0 + (i + 0.5) / 128.0 : 2.0 + (i - 128 + 0.5) / 64.0;
        EXPECT_EQ(detail::rsqrt_table[i], std::lround(65536.0 / std::sqrt(u))) << i;
    }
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
