// The adaptive bound's integer helpers (shade/adaptive.hpp) against plain references: each was
// rewritten to avoid 64-bit multiply and divide calls on a Cortex-M0, and must return exactly what
// the 64-bit (or 128-bit) formula does. Boundary sets plus a seeded sweep (the seed is printed).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "shade_test_util.hpp"

using namespace q3d::shade;

namespace {

std::uint64_t sat_mul_reference(std::uint64_t a, std::uint64_t b) {
    const unsigned __int128 p = static_cast<unsigned __int128>(a) * b;
    const unsigned __int128 cap = static_cast<unsigned __int128>(1) << 63;
    return static_cast<std::uint64_t>(p > cap ? cap : p);
}

// approx_sqrt64 as it was written first: the shift found by stepping the 64-bit value.
std::uint64_t approx_sqrt64_reference(std::uint64_t x) {
    if (x == 0) return 0;
    int sh = 0;
    while ((x >> sh) > 0xFFFFFFFFu) sh += 2;
    const std::uint32_t y = static_cast<std::uint32_t>(x >> sh);
    const q3d::scaled_u16 r = q3d::rsqrt32(y);
    return ((std::uint64_t(y) * r.m) >> r.shift) << (sh / 2);
}

// Values around every power of two (and 0, 1, the top), the edges these helpers branch on.
std::vector<std::uint64_t> boundary_values() {
    std::vector<std::uint64_t> v{0, 1, 2, 3, UINT64_MAX, UINT64_MAX - 1};
    for (int b = 1; b < 64; ++b) {
        const std::uint64_t p = std::uint64_t(1) << b;
        for (std::uint64_t d : {p - 2, p - 1, p, p + 1, p + 2, p + p / 2}) v.push_back(d);
    }
    return v;
}

std::uint64_t random_value(std::mt19937_64& rng) {
    const int bits = static_cast<int>(rng() % 65);  // every magnitude equally often
    return bits == 0 ? 0 : rng() >> (64 - bits);
}

}  // namespace

TEST(ShadeAdaptiveArith, SatMulIsTheSaturatedProduct) {
    const std::vector<std::uint64_t> v = boundary_values();
    for (std::uint64_t a : v)
        for (std::uint64_t b : v) ASSERT_EQ(detail::sat_mul(a, b), sat_mul_reference(a, b)) << a << " * " << b;
    std::mt19937_64 rng(shade_test::seed("sat_mul"));
    for (int i = 0; i < 2000000; ++i) {
        const std::uint64_t a = random_value(rng), b = random_value(rng);
        ASSERT_EQ(detail::sat_mul(a, b), sat_mul_reference(a, b)) << a << " * " << b;
    }
}

TEST(ShadeAdaptiveArith, CeilDivSixTimes2To32IsTheQuotient) {
    const std::uint64_t d = std::uint64_t(6) << 32;
    auto check = [&](std::uint64_t x) {
        ASSERT_EQ(detail::ceil_div_6_2_32(x), (x + d - 1) / d) << x;
    };
    for (std::uint64_t x : boundary_values())
        if (x <= (std::uint64_t(1) << 63)) check(x);
    for (std::uint64_t k = 0; k < 4096; ++k)
        for (std::uint64_t x : {k * d - 1, k * d, k * d + 1}) check(x);
    std::mt19937_64 rng(shade_test::seed("ceil_div_6_2_32"));
    for (int i = 0; i < 1000000; ++i) check(random_value(rng) >> 1);
}

TEST(ShadeAdaptiveArith, ApproxSqrt64KeepsItsValues) {
    for (std::uint64_t x : boundary_values()) ASSERT_EQ(approx_sqrt64(x), approx_sqrt64_reference(x)) << x;
    std::mt19937_64 rng(shade_test::seed("approx_sqrt64"));
    for (int i = 0; i < 1000000; ++i) {
        const std::uint64_t x = random_value(rng);
        ASSERT_EQ(approx_sqrt64(x), approx_sqrt64_reference(x)) << x;
    }
}

// The ARMv6-M forms of the bounds' products (mul_u64_split, mul_s64_split, dot3_split), run here on
// any CPU: the plain C++ products, on boundary values and a seeded sweep of every magnitude.
TEST(ShadeAdaptiveArith, SplitProductsAreThePlainProducts) {
    const std::vector<std::uint64_t> v = boundary_values();
    for (std::uint64_t a : v)
        for (std::uint64_t b : v) ASSERT_EQ(detail::mul_u64_split(a, b), a * b) << a << " * " << b;
    std::mt19937_64 rng(shade_test::seed("SplitProductsAreThePlainProducts"));
    auto signed_value = [&](int max_bits) {  // |value| < 2^max_bits, every magnitude
        const int bits = static_cast<int>(rng() % static_cast<std::uint64_t>(max_bits + 1));
        const std::int64_t m = bits == 0 ? 0 : static_cast<std::int64_t>(rng() >> (64 - bits));
        return (rng() & 1) != 0 ? -m : m;
    };
    for (int i = 0; i < 1000000; ++i) {
        const std::uint64_t a = random_value(rng), b = random_value(rng);
        ASSERT_EQ(detail::mul_u64_split(a, b), a * b) << a << " * " << b;
        const std::int64_t x = signed_value(31), y = signed_value(31);  // |x * y| < 2^62
        ASSERT_EQ(detail::mul_s64_split(x, y), x * y) << x << " * " << y;
        const std::int32_t p[3] = {static_cast<std::int32_t>(signed_value(17)), static_cast<std::int32_t>(signed_value(17)),
                                   static_cast<std::int32_t>(signed_value(17))};
        const std::int32_t q[3] = {static_cast<std::int32_t>(signed_value(31)), static_cast<std::int32_t>(signed_value(18)),
                                   static_cast<std::int32_t>(signed_value(16))};
        const std::int64_t w[3] = {signed_value(33), signed_value(17), signed_value(16)};
        ASSERT_EQ(detail::dot3_split(p, q), std::int64_t(p[0]) * q[0] + std::int64_t(p[1]) * q[1] + std::int64_t(p[2]) * q[2]);
        ASSERT_EQ(detail::dot3_split(p, w), p[0] * w[0] + p[1] * w[1] + p[2] * w[2]);
    }
    for (std::int64_t e : {std::int64_t(-32769), std::int64_t(-32768), std::int64_t(32767), std::int64_t(32768),
                           std::int64_t(-65536), std::int64_t(65535), std::int64_t(65536), INT64_C(1) << 40})
        for (std::int64_t f : {std::int64_t(-32768), std::int64_t(32767), std::int64_t(-65535), std::int64_t(65535)})
            ASSERT_EQ(detail::mul_s64_split(e, f), e * f) << e << " * " << f;
}
