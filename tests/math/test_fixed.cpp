// tests/math/test_fixed.cpp - q<I, F>: saturation and wrap at the extremes, rounding of *, ratio and
// convert, exhaustive where the input is 16 bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "q3d/fixed.hpp"
#include "seed.hpp"

using namespace q3d;

namespace {

// Exact rounding references (ties toward +infinity) on integers.
std::int64_t floor_div_pow2(std::int64_t v, int s) { return v >> s; }
std::int64_t round_half_up(std::int64_t v, int s) { return floor_div_pow2(v + (std::int64_t(1) << (s - 1)), s); }
std::int64_t wrap16(std::int64_t v) { return static_cast<std::int16_t>(static_cast<std::uint16_t>(v & 0xFFFF)); }
std::int64_t sat(std::int64_t v, std::int64_t lo, std::int64_t hi) { return v < lo ? lo : (v > hi ? hi : v); }

const std::int32_t edge32[] = {0, 1, -1, 2, -2, 0xFFFF, 0x10000, -0xFFFF, -0x10000, 0x7FFF, 0x8000, -0x8000,
                               0x7FFFFFFF, -0x7FFFFFFF, INT32_MIN, 0x40000000, -0x40000000, 12345678, -87654321};
const std::int16_t edge16[] = {0, 1, -1, 2, -2, 0x7FFF, -0x7FFF, INT16_MIN, 0x4000, -0x4000, 0x3FFF, 0x100, -0x100, 181};

} // namespace

TEST(Fixed, ConstantsAndLayout) {
    static_assert(sizeof(q16_16) == 4 && sizeof(q2_14) == 2 && sizeof(q<4, 4>) == 1);
    static_assert(q2_14::one().raw() == 16384 && q16_16::one().raw() == 65536);
    static_assert(q1_15::one() == q1_15::max(), "1.0 does not fit q1_15: saturates");
    static_assert(q16_16::max().raw() == INT32_MAX && q16_16::min().raw() == INT32_MIN);
    static_assert(q16_16::from_int(40000) == q16_16::max() && q16_16::from_int(-40000) == q16_16::min());
    static_assert(q16_16::from_int(-32768).raw() == INT32_MIN);
    static_assert(q16_16::ratio(1, 3).raw() == 21845 && q16_16::ratio(-1, 3).raw() == -21845);
    static_assert(q16_16::ratio(1, 2).raw() == 32768);
}

TEST(Fixed, AddSubWrapAndSaturate) {
    for (std::int32_t a : edge32)
        for (std::int32_t b : edge32) {
            const q16_16 x = q16_16::from_raw(a), y = q16_16::from_raw(b);
            const std::int64_t s = std::int64_t(a) + b, d = std::int64_t(a) - b;
            EXPECT_EQ((x + y).raw(), static_cast<std::int32_t>(static_cast<std::uint32_t>(s)));
            EXPECT_EQ((x - y).raw(), static_cast<std::int32_t>(static_cast<std::uint32_t>(d)));
            EXPECT_EQ(add_sat(x, y).raw(), sat(s, INT32_MIN, INT32_MAX));
            EXPECT_EQ(sub_sat(x, y).raw(), sat(d, INT32_MIN, INT32_MAX));
        }
    EXPECT_EQ((-q16_16::min()).raw(), INT32_MIN);  // wraps like the hardware
    EXPECT_EQ((-q2_14::min()).raw(), INT16_MIN);
    EXPECT_EQ(add_sat(q2_14::max(), q2_14::epsilon()), q2_14::max());
    EXPECT_EQ(sub_sat(q2_14::min(), q2_14::epsilon()), q2_14::min());
}

TEST(Fixed, MultiplyRoundingAtExtremes32) {
    for (std::int32_t a : edge32)
        for (std::int32_t b : edge32) {
            const q16_16 x = q16_16::from_raw(a), y = q16_16::from_raw(b);
            const std::int64_t p = std::int64_t(a) * b;
            const std::int64_t r = round_half_up(p, 16);
            EXPECT_EQ((x * y).raw(), static_cast<std::int32_t>(static_cast<std::uint32_t>(r & 0xFFFFFFFF)));
            EXPECT_EQ(mul_sat(x, y).raw(), sat(r, INT32_MIN, INT32_MAX));
            EXPECT_EQ(mul_floor(x, y).raw(), static_cast<std::int32_t>(static_cast<std::uint32_t>((p >> 16) & 0xFFFFFFFF)));
        }
    EXPECT_EQ(mul_sat(q16_16::min(), q16_16::min()), q16_16::max());
    EXPECT_EQ(mul_sat(q16_16::min(), q16_16::max()), q16_16::min());
}

// Every q2_14 value times each of a boundary set: 32-bit rounding equals the exact reference.
TEST(Fixed, MultiplyExhaustive16) {
    for (std::int32_t a = INT16_MIN; a <= INT16_MAX; ++a)
        for (std::int16_t b : edge16) {
            const q2_14 x = q2_14::from_raw(static_cast<std::int16_t>(a)), y = q2_14::from_raw(b);
            const std::int64_t r = round_half_up(std::int64_t(a) * b, 14);
            ASSERT_EQ((x * y).raw(), wrap16(r)) << a << " * " << b;
            ASSERT_EQ(mul_sat(x, y).raw(), sat(r, INT16_MIN, INT16_MAX)) << a << " * " << b;
            // Against double: the rounded product is within 0.5 LSB of the real product (unsaturated).
            const double exact = (a / 16384.0) * (b / 16384.0) * 16384.0;
            if (std::fabs(exact) < 32767) {
                ASSERT_LE(std::fabs(mul_sat(x, y).raw() - exact), 0.5);
            }
        }
}

TEST(Fixed, ConvertExhaustiveFrom16Bit) {
    double max_err = 0;
    for (std::int32_t a = INT16_MIN; a <= INT16_MAX; ++a) {
        const q2_14 x = q2_14::from_raw(static_cast<std::int16_t>(a));
        // Widening is exact.
        ASSERT_EQ((x.convert<16, 16>().raw()), a * 4);
        ASSERT_EQ((x.convert<4, 12>().raw()), sat(round_half_up(a, 2), INT16_MIN, INT16_MAX));
        // q2_14 -> q1_15 saturates above 1 - 2^-15.
        ASSERT_EQ((x.convert<1, 15>().raw()), sat(std::int64_t(a) * 2, INT16_MIN, INT16_MAX));
        // q2_14 -> q8_8: rounds to nearest, ties up.
        const std::int32_t r = x.convert<8, 8>().raw();
        ASSERT_EQ(r, round_half_up(a, 6));
        max_err = std::fmax(max_err, std::fabs(r - a / 64.0));
    }
    std::printf("q3d-math: convert q2_14 -> q8_8 max error %.3f LSB over all 65536 inputs\n", max_err);
    EXPECT_LE(max_err, 0.5);
    // Narrowing 32 -> 16 saturates at both ends.
    EXPECT_EQ((q16_16::max().convert<2, 14>()), q2_14::max());
    EXPECT_EQ((q16_16::min().convert<2, 14>()), q2_14::min());
    EXPECT_EQ((q16_16::from_raw(-1).convert<2, 14>().raw()), 0);      // -2^-16 rounds to 0 (ties up)
    EXPECT_EQ((q16_16::from_raw(-2).convert<2, 14>().raw()), 0);      // -0.5 LSB ties toward +infinity
    EXPECT_EQ((q16_16::from_raw(-3).convert<2, 14>().raw()), -1);
}

TEST(Fixed, RoundAndFloorInt) {
    EXPECT_EQ(q16_16::from_raw(0x8000).round_int(), 1);
    EXPECT_EQ(q16_16::from_raw(-0x8000).round_int(), 0);
    EXPECT_EQ(q16_16::from_raw(-0x8001).round_int(), -1);
    EXPECT_EQ(q16_16::from_raw(-1).floor_int(), -1);
    EXPECT_EQ(q16_16::max().round_int(), 32768);
    EXPECT_EQ(q16_16::min().floor_int(), -32768);
}

TEST(Fixed, RatioExtremes) {
    EXPECT_EQ(q16_16::ratio(1, 0), q16_16::max());
    EXPECT_EQ(q16_16::ratio(0, 0), q16_16::max());
    EXPECT_EQ(q16_16::ratio(-1, 0), q16_16::min());
    EXPECT_EQ(q16_16::ratio(INT64_MIN, -1), q16_16::max());
    EXPECT_EQ(q16_16::ratio(INT64_MIN, 1), q16_16::min());
    EXPECT_EQ(q16_16::ratio(INT64_MAX, INT64_MAX), q16_16::one());
    EXPECT_EQ(q16_16::ratio(INT64_MIN, INT64_MIN), q16_16::one());
    EXPECT_EQ(q16_16::ratio(-32768, 1), q16_16::min());
    EXPECT_EQ(q16_16::ratio(32768, 1), q16_16::max());
    EXPECT_EQ(q16_16::ratio(1, 131072).raw(), 1);   // 0.5 LSB: ties away from zero
    EXPECT_EQ(q16_16::ratio(-1, 131072).raw(), -1);
    EXPECT_EQ(q16_16::ratio(1, 131073).raw(), 0);
    EXPECT_EQ(q2_14::ratio(2, 1), q2_14::max());
    EXPECT_EQ(q2_14::ratio(-2, 1), q2_14::min());
    EXPECT_EQ(q1_15::ratio(-1, 1), q1_15::min());
    EXPECT_EQ(q1_15::ratio(1, 1), q1_15::max());
}

TEST(Fixed, RatioRandomSweepAgainstLongDouble) {
    const std::uint64_t seed = q3d_test::sweep_seed("Fixed.RatioRandomSweep");
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 1000000; ++i) {
        const std::int64_t n = static_cast<std::int64_t>(rng()) >> (rng() % 64);
        std::int64_t d = static_cast<std::int64_t>(rng()) >> (rng() % 64);
        if (d == 0) d = 1;
        const long double exact = static_cast<long double>(n) / d * 65536.0L;
        const long double rounded = exact >= 0 ? std::floor(exact + 0.5L) : -std::floor(-exact + 0.5L);
        const long double want = rounded > INT32_MAX ? INT32_MAX : (rounded < INT32_MIN ? INT32_MIN : rounded);
        // long double has 64 mantissa bits: ties can be misjudged only far below the tested values'
        // resolution, so compare within 1 LSB and require exactness where |exact| is small.
        const std::int32_t got = q16_16::ratio(n, d).raw();
        ASSERT_LE(std::fabs(static_cast<long double>(got) - want), std::fabs(exact) < 1e9L ? 0.0L : 1.0L)
            << n << " / " << d << " seed " << seed;
    }
}

TEST(Fixed, MulAsMixesFormats) {
    const q2_14 a = q2_14::from_raw(16384), b = q2_14::from_raw(-8192);
    EXPECT_EQ((mul_as<q16_16>(a, b)).raw(), -32768);
    EXPECT_EQ((mul_as<q1_15>(q16_16::from_raw(0x8000), q2_14::from_raw(0x4000))).raw(), 0x4000);
}
