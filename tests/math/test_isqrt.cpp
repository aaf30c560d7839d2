// tests/math/test_isqrt.cpp - isqrt32 / isqrt64 are exact floors.
#include <gtest/gtest.h>

#include "measure.hpp"
#include "q3d/math/isqrt.hpp"
#include "seed.hpp"

using namespace q3d;
using namespace q3d_test;

TEST(Isqrt, Constexpr) {
    static_assert(isqrt32(0) == 0 && isqrt32(1) == 1 && isqrt32(3) == 1 && isqrt32(4) == 2);
    static_assert(isqrt32(0xFFFFFFFFu) == 65535 && isqrt32(0xFFFE0001u) == 65535 && isqrt32(0xFFFE0000u) == 65534);
    static_assert(isqrt64(~0ull) == 0xFFFFFFFFu && isqrt64(0xFFFFFFFE00000001ull) == 0xFFFFFFFFu);
}

TEST(Isqrt, Exhaustive32Below2To20) {
    const error_stat e = isqrt32_error_range(0, 1u << 20);
    RecordProperty("max_error", describe(e));
    EXPECT_EQ(e.max_err, 0) << describe(e);
}

TEST(Isqrt, AroundEverySquare32) {
    const error_stat e = isqrt32_error_squares();
    EXPECT_EQ(e.max_err, 0) << describe(e);
}

TEST(Isqrt, RandomSweep64) {
    const error_stat e = isqrt64_error_random(sweep_seed("Isqrt.RandomSweep64"), 1000000);
    EXPECT_EQ(e.max_err, 0) << describe(e);
}
