// tests/math/test_recip.cpp - recip32 (table + Newton), recip_q16_16, the 64-bit divisions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "measure.hpp"
#include "q3d/math/recip.hpp"
#include "seed.hpp"

using namespace q3d;
using namespace q3d_test;

namespace {
// Asserted bound, in LSB of the mantissa m: the maximum over every uint32 (0.749, measured by
// q3d_math_report --exhaustive32; docs/fixed-point.md), so no sweep can legitimately exceed it.
constexpr double recip_bound = 0.75;

void report(const char* name, const error_stat& e) {
    std::printf("q3d-math: %s: %s\n", name, describe(e).c_str());
    ::testing::Test::RecordProperty(name, describe(e));
}
} // namespace

TEST(Recip, TableEntries) {
    for (int i = 0; i < 256; ++i)
        EXPECT_EQ(detail::recip_table[i], std::lround(65536.0 / (1.0 + (i + 0.5) / 256.0))) << i;
}

TEST(Recip, MantissaRangeAndPowersOfTwo) {
    for (int b = 0; b < 32; ++b) {
        const scaled_u16 r = recip32(1u << b);
        EXPECT_EQ(r.m, 32768u);
        EXPECT_EQ(r.shift, 15 + b);
    }
    EXPECT_EQ(recip32(0).m, recip32(1).m);
    EXPECT_EQ(recip32(0).shift, recip32(1).shift);
    for (std::uint32_t x : {3u, 0xFFFFu, 0x10000u, 0x10001u, 0x7FFFFFFFu, 0x80000001u, 0xFFFFFFFFu}) {
        const scaled_u16 r = recip32(x);
        EXPECT_GE(r.m, 32768u);
        EXPECT_LT(r.m, 65536u);
        EXPECT_GE(r.shift, 15);
        EXPECT_LE(r.shift, 47);
    }
}

// Every 16-bit input (and one bit more), and every 16-bit mantissa after the normalising shift.
TEST(Recip, ExhaustiveSmallAndMantissas) {
    const error_stat a = recip_error_range(1, 1u << 17), b = recip_error_mantissas();
    report("recip32 [1, 2^17]", a);
    report("recip32 mantissas", b);
    EXPECT_LE(a.max_err, recip_bound);
    EXPECT_LE(b.max_err, recip_bound);
}

TEST(Recip, RandomSweep) {
    const error_stat e = recip_error_random(sweep_seed("Recip.RandomSweep"), 1000000);
    report("recip32 random", e);
    EXPECT_LE(e.max_err, recip_bound);
}

TEST(Recip, Q16_16SaturationAndSign) {
    EXPECT_EQ(recip_q16_16(q16_16::from_raw(0)), q16_16::max());
    EXPECT_EQ(recip_q16_16(q16_16::from_raw(1)), q16_16::max());
    EXPECT_EQ(recip_q16_16(q16_16::from_raw(2)), q16_16::max());
    EXPECT_EQ(recip_q16_16(q16_16::from_raw(-2)).raw(), -INT32_MAX);
    EXPECT_EQ(recip_q16_16(q16_16::one()), q16_16::one());
    EXPECT_EQ(recip_q16_16(-q16_16::one()), -q16_16::one());
    EXPECT_EQ(recip_q16_16(q16_16::from_int(2)).raw(), 32768);
    EXPECT_EQ(recip_q16_16(q16_16::from_raw(INT32_MIN)).raw(), -2);
    EXPECT_EQ(recip_q16_16(q16_16::max()).raw(), 2);
}

TEST(Recip, Q16_16RandomSweep) {
    const error_stat e = recip_q16_16_rel_error(sweep_seed("Recip.Q16_16RandomSweep"), 1000000);
    report("recip_q16_16 random", e);
    EXPECT_LE(e.max_err, 2.0);  // measured ~1.5 (docs/fixed-point.md)
}

namespace {
std::int64_t ref_div_round(std::int64_t n, std::int64_t d) {
    const __int128 N = n, D = d;
    const __int128 an = N < 0 ? -N : N, ad = D < 0 ? -D : D;
    __int128 q = an / ad;
    if (2 * (an % ad) >= ad) ++q;
    if ((N < 0) != (D < 0)) q = -q;
    return q > INT64_MAX ? INT64_MAX : static_cast<std::int64_t>(q);
}
std::int64_t ref_div_floor(std::int64_t n, std::int64_t d) {
    const __int128 N = n, D = d;
    __int128 q = N / D;
    if ((N % D != 0) && ((N < 0) != (D < 0))) --q;
    return q > INT64_MAX ? INT64_MAX : static_cast<std::int64_t>(q);
}
const std::int64_t edge64[] = {0, 1, -1, 2, -2, 3, -3, 0xFFFF, 0x10000, 0xFFFFFFFF, 0x100000000, INT32_MAX,
                               INT32_MIN, INT64_MAX, INT64_MIN, INT64_MAX - 1, INT64_MIN + 1, 1000000007};
} // namespace

TEST(Div64, BoundarySet) {
    for (std::int64_t n : edge64)
        for (std::int64_t d : edge64) {
            if (d == 0) {
                EXPECT_EQ(div_round_s64(n, d), n > 0 ? INT64_MAX : (n < 0 ? INT64_MIN : 0));
                EXPECT_EQ(div_floor_s64(n, d), n > 0 ? INT64_MAX : (n < 0 ? INT64_MIN : 0));
                continue;
            }
            EXPECT_EQ(div_round_s64(n, d), ref_div_round(n, d)) << n << " / " << d;
            EXPECT_EQ(div_floor_s64(n, d), ref_div_floor(n, d)) << n << " / " << d;
        }
    EXPECT_EQ(div_round_s64(5, 2), 3);
    EXPECT_EQ(div_round_s64(-5, 2), -3);
    EXPECT_EQ(div_floor_s64(-5, 2), -3);
    EXPECT_EQ(div_floor_s64(5, -2), -3);
}

TEST(Div64, RandomSweep) {
    const std::uint64_t seed = sweep_seed("Div64.RandomSweep");
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 1000000; ++i) {
        const std::int64_t n = static_cast<std::int64_t>(rng()) >> (rng() % 64);
        std::int64_t d = static_cast<std::int64_t>(rng()) >> (rng() % 64);
        if (d == 0) d = -1;
        ASSERT_EQ(div_round_s64(n, d), ref_div_round(n, d)) << n << " / " << d << " seed " << seed;
        ASSERT_EQ(div_floor_s64(n, d), ref_div_floor(n, d)) << n << " / " << d << " seed " << seed;
    }
}

// apply_scaled(x, recip32(d)) is x / d within 1 LSB, for every 16-bit x and a set of divisors.
TEST(Recip, ApplyScaledDividesEverySixteenBitValue) {
    for (std::uint32_t d : {1u, 2u, 3u, 7u, 10u, 31u, 32u, 33u, 100u, 255u, 1000u, 32767u, 65535u, 1u << 20}) {
        const scaled_u16 r = recip32(d);
        for (std::int32_t x = -32767; x <= 32767; ++x) {
            const double exact = double(x) / d;
            ASSERT_LE(std::fabs(apply_scaled(x, r) - exact), 1.0) << x << " / " << d;
        }
    }
    EXPECT_EQ(apply_scaled(5, scaled_u16{32768, 40}), 0);
    EXPECT_EQ(apply_scaled(-3, scaled_u16{32768, 0}), -98304);
}
