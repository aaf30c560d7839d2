// tests/math/test_pow.cpp - t^n by repeated squaring and by interpolated table, exhaustive over t.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>

#include "measure.hpp"
#include "q3d/math/pow.hpp"

using namespace q3d;
using namespace q3d_test;

TEST(Pow, EdgeValues) {
    static_assert(pow_unit_int(0, 0) == 32768 && pow_unit_int(12345, 0) == 32768);
    static_assert(pow_unit_int(32768, 1024) == 32768 && pow_unit_int(0, 5) == 0);
    static_assert(pow_unit_int(16384, 1) == 16384 && pow_unit_int(16384, 2) == 8192);
    EXPECT_EQ(pow_unit_int(0xFFFFFFFFu, 7), 32768u);  // above 1.0: saturated
    EXPECT_EQ(pow_unit_int(16384, 15), 1u);           // 2^-15
    EXPECT_EQ(pow_unit_int(16384, 16), 1u);           // 2^-16 rounds up (ties up)
    EXPECT_LE(pow_unit_int(16384, 17), 1u);           // 0.25 LSB exact; the rounded squarings carry 1
    EXPECT_EQ(pow_unit_int(16384, 40), 0u);
}

// Every t for every n in 1..256 and some larger exponents (measured bounds: docs/fixed-point.md).
TEST(Pow, RepeatedSquaringExhaustive) {
    error_stat all;
    for (std::uint32_t n = 1; n <= 256; ++n) {
        const error_stat e = pow_int_error(n);
        all.merge(e);
        ASSERT_LE(e.max_err, 35.0) << "n = " << n << ": " << describe(e);
    }
    for (std::uint32_t n : {300u, 512u, 1000u, 1024u}) {
        const error_stat e = pow_int_error(n);
        ASSERT_LE(e.max_err, 46.0) << "n = " << n << ": " << describe(e);
    }
    std::printf("q3d-math: pow_unit_int n = 1..256: %s (%.3f / 255)\n", describe(all).c_str(), all.max_err * 255 / 32768);
    RecordProperty("pow_unit_int", describe(all));
}

TEST(Pow, TableBuildErrors) {
    std::uint16_t buf[300];
    pow_table t;
    EXPECT_EQ(t.build(nullptr, 300, 8, 10), status::bad_argument);
    EXPECT_EQ(t.build(buf, 300, 0, 10), status::bad_argument);
    EXPECT_EQ(t.build(buf, 300, 16, 10), status::bad_argument);
    EXPECT_EQ(t.build(buf, 256, 8, 10), status::buffer_too_small);
    // Unbuilt (or failed) tables are the identity t^1.
    for (std::uint32_t v = 0; v <= 32768; v += 7) EXPECT_EQ(t.lookup(v), v);
    EXPECT_EQ(t.lookup(40000), 32768u);
    ASSERT_EQ(t.build(buf, 300, 8, 10), status::ok);
    EXPECT_EQ(pow_table::entries_for(8), 257u);
    EXPECT_EQ(t.lookup(0), 0u);
    EXPECT_EQ(t.lookup(32768), 32768u);
    EXPECT_EQ(t.lookup(99999), 32768u);
    EXPECT_EQ(t.exponent(), 10u);
    EXPECT_EQ(t.bits(), 8);
}

TEST(Pow, FullTableIsExactlyRounded) {
    static std::uint16_t buf[32769];
    pow_table t;
    ASSERT_EQ(t.build(buf, 32769, 15, 37), status::ok);
    const error_stat e = pow_table_error(15, 37);
    EXPECT_LE(e.max_err, 0.5 + 1e-6) << describe(e);
}

// Interpolation error stays under h^2/8 * max f'' + 1 LSB (f = t^n, h = 2^-bits), for every n;
// docs/fixed-point.md's figures: 2^8 entries, n = 128: ~6/255; 2^10 entries: ~0.46/255.
TEST(Pow, TableExhaustive) {
    for (int bits : {8, 10}) {
        for (std::uint32_t n = 1; n <= 256; ++n) {
            const error_stat e = pow_table_error(bits, n);
            const double bound = 32768.0 * n * (n - 1) / (8.0 * double(1u << bits) * double(1u << bits)) + 1.0;
            ASSERT_LE(e.max_err, bound) << "bits " << bits << " n " << n << ": " << describe(e);
        }
    }
    const double e8 = pow_table_error(8, 128).max_err * 255 / 32768, e10 = pow_table_error(10, 128).max_err * 255 / 32768;
    std::printf("q3d-math: pow_table n = 128: 2^8+1 entries %.2f/255, 2^10+1 entries %.3f/255\n", e8, e10);
    EXPECT_NEAR(e8, 6.2, 0.2);
    EXPECT_NEAR(e10, 0.47, 0.02);
}

// bits_for(n) keeps the table within half an 8-bit LSB (plus the entries' own rounding).
TEST(Pow, BitsForMeetsHalfAnEightBitLsb) {
    static_assert(pow_table::bits_for(1) == 1 && pow_table::bits_for(64) == 9 && pow_table::bits_for(256) == 11);
    static_assert(pow_table::bits_for(100000) == 15);
    for (std::uint32_t n : {2u, 5u, 16u, 64u, 128u, 256u, 1024u}) {
        const error_stat e = pow_table_error(pow_table::bits_for(n), n);
        EXPECT_LE(e.max_err * 255 / 32768, 0.5 + 0.01) << "n " << n << ": " << describe(e);
    }
}
