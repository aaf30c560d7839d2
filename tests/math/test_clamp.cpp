// tests/math/test_clamp.cpp - clamps and saturations (exhaustive over 16-bit-range inputs).
#include <gtest/gtest.h>

#include <cstdint>

#include "q3d/math/bits.hpp"
#include "q3d/math/clamp.hpp"

using namespace q3d;

TEST(Clamp, SaturateExhaustiveAround16Bit) {
    for (std::int32_t v = -70000; v <= 70000; ++v) {
        ASSERT_EQ(saturate_u8(v), v < 0 ? 0 : (v > 255 ? 255 : v));
        ASSERT_EQ(saturate_u16(v), v < 0 ? 0 : (v > 65535 ? 65535 : v));
        ASSERT_EQ(saturate_i16(v), v < -32768 ? -32768 : (v > 32767 ? 32767 : v));
        ASSERT_EQ(saturate_unit15(v), static_cast<std::uint32_t>(v < 0 ? 0 : (v > 32768 ? 32768 : v)));
    }
}

TEST(Clamp, Extremes) {
    EXPECT_EQ(saturate_u8(INT32_MIN), 0);
    EXPECT_EQ(saturate_u8(INT32_MAX), 255);
    EXPECT_EQ(clamp_i32(INT32_MIN, -5, 5), -5);
    EXPECT_EQ(clamp_i32(7, 5, -5), -5);  // lo > hi: documented to give hi
    EXPECT_EQ(abs_u32(INT32_MIN), 0x80000000u);
    EXPECT_EQ(abs_u32(-1), 1u);
    EXPECT_EQ(clamp_u32(0xFFFFFFFFu, 1, 9), 9u);
    EXPECT_EQ(min_i32(INT32_MIN, INT32_MAX), INT32_MIN);
    EXPECT_EQ(max_u32(0, 0xFFFFFFFFu), 0xFFFFFFFFu);
}

TEST(Bits, Clz32) {
    EXPECT_EQ(clz32(0), 32);
    EXPECT_EQ(clz32(1), 31);
    EXPECT_EQ(clz32(0xFFFFFFFFu), 0);
    for (int b = 0; b < 32; ++b) {
        EXPECT_EQ(clz32(1u << b), 31 - b);
        EXPECT_EQ(clz32((1u << b) | 1u), 31 - b);
    }
}

// bit_length32 (the comparison ladder above 2^28, clz32 below) against 32 - clz32: every 16-bit x,
// every bit boundary and its neighbours, and the whole top range in steps.
TEST(Bits, BitLength32) {
    for (std::uint32_t x = 0; x <= 0xFFFFu; ++x) ASSERT_EQ(bit_length32(x), 32 - clz32(x)) << x;
    for (int b = 0; b < 32; ++b)
        for (std::uint32_t x : {(1u << b) - 1u, 1u << b, (1u << b) + 1u, (2u << b) - 1u})
            ASSERT_EQ(bit_length32(x), 32 - clz32(x)) << x;
    for (std::uint64_t x = 1u << 28; x <= 0xFFFFFFFFu; x += 4099u)
        ASSERT_EQ(bit_length32(std::uint32_t(x)), 32 - clz32(std::uint32_t(x))) << x;
    EXPECT_EQ(bit_length32(0xFFFFFFFFu), 32);
}

// The CLZ-free path of CPUs without CLZ (Cortex-M0), tested here on every host: every x >= 2^28 in
// steps, every top-nibble boundary and its neighbours.
TEST(Bits, BitLengthTop) {
    for (std::uint64_t x = 1u << 28; x <= 0xFFFFFFFFu; x += 4099u)
        ASSERT_EQ(detail::bit_length_top(std::uint32_t(x)), 32 - clz32(std::uint32_t(x))) << x;
    for (std::uint32_t t = 1; t < 16; ++t)
        for (std::uint32_t x : {t << 28, (t << 28) - 1u, (t << 28) + 1u, (t << 28) | 0x0FFFFFFFu})
            if (x >= (1u << 28)) {
                ASSERT_EQ(detail::bit_length_top(x), 32 - clz32(x)) << x;
            }
}
