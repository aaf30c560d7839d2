// tests/math/test_trig.cpp - sin/cos of a binary angle, exhaustive over all 65536 angles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "measure.hpp"
#include "q3d/math/trig.hpp"

using namespace q3d;
using namespace q3d_test;

namespace {
void report(const char* name, const error_stat& e) {
    std::printf("q3d-math: %s: %s\n", name, describe(e).c_str());
    ::testing::Test::RecordProperty(name, describe(e));
}
} // namespace

TEST(Trig, TableEntries) {
    for (int i = 0; i <= 256; ++i)
        EXPECT_EQ(detail::sin_table_q30[i], static_cast<std::uint32_t>(std::llround(std::sin(i * M_PI / 512) * 1073741824.0)));
}

TEST(Trig, ExactAtQuarterTurns) {
    const std::uint16_t a[] = {0, 16384, 32768, 49152};
    const int s[] = {0, 1, 0, -1}, c[] = {1, 0, -1, 0};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(sin_q2_14(a[i]).raw(), s[i] * 16384);
        EXPECT_EQ(cos_q2_14(a[i]).raw(), c[i] * 16384);
        EXPECT_EQ(sin_q16_16(a[i]).raw(), s[i] * 65536);
        EXPECT_EQ(cos_q16_16(a[i]).raw(), c[i] * 65536);
    }
}

TEST(Trig, OddSymmetryAndRangeEveryAngle) {
    for (std::uint32_t a = 0; a < 65536; ++a) {
        const auto na = static_cast<std::uint16_t>(65536u - a);
        ASSERT_EQ(sin_q2_14(na).raw(), -sin_q2_14(static_cast<std::uint16_t>(a)).raw()) << a;
        ASSERT_EQ(cos_q2_14(na).raw(), cos_q2_14(static_cast<std::uint16_t>(a)).raw()) << a;
        ASSERT_LE(std::abs(sin_q2_14(static_cast<std::uint16_t>(a)).raw()), 16384);
        ASSERT_LE(std::abs(sin_q16_16(static_cast<std::uint16_t>(a)).raw()), 65536);
    }
}

TEST(Trig, ExhaustiveErrorQ2_14) {
    const error_stat s = sin_q2_14_error(), c = cos_q2_14_error();
    report("sin_q2_14", s);
    report("cos_q2_14", c);
    EXPECT_LE(s.max_err, 0.6);  // measured 0.573
    EXPECT_LE(c.max_err, 0.6);
    EXPECT_LE(s.max_int_err, 1);
}

TEST(Trig, ExhaustiveErrorQ16_16) {
    const error_stat s = sin_q16_16_error(), c = cos_q16_16_error();
    report("sin_q16_16", s);
    report("cos_q16_16", c);
    EXPECT_LE(s.max_err, 0.85);  // measured 0.806
    EXPECT_LE(c.max_err, 0.85);
}
