// tests/math/test_intdiv.cpp - the rounding divisions of math/intdiv.hpp against a 128-bit reference:
// every int16 numerator with every divisor 1..256, every positive int16 divisor with the boundary
// numerators, int32 and int64 boundary sets, and seeded sweeps over all magnitudes.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "q3d/math/intdiv.hpp"
#include "seed.hpp"

using namespace q3d;

namespace {

using i128 = __int128;

// The exact quotients, by a different method: the truncated 128-bit quotient, adjusted.
i128 ref_floor(i128 n, i128 d) { return n / d - ((n % d != 0 && n < 0) ? 1 : 0); }
i128 ref_ceil(i128 n, i128 d) { return n / d + ((n % d != 0 && n > 0) ? 1 : 0); }
i128 ref_half_up(i128 n, i128 d) { return ref_floor(2 * n + d, 2 * d); }  // floor(n/d + 1/2)
// Mirrored half-up: a negative tie goes toward -infinity, away from zero.
i128 ref_half_away(i128 n, i128 d) { return n < 0 ? -ref_half_up(-n, d) : ref_half_up(n, d); }

// Mismatches of all four int64 forms at (n, d); 0 when every one is exact.
int mismatches64(std::int64_t n, std::int64_t d) {
    return (floor_div(n, d) != ref_floor(n, d)) + (ceil_div(n, d) != ref_ceil(n, d)) +
           (round_half_up_div(n, d) != ref_half_up(n, d)) + (round_half_away_div(n, d) != ref_half_away(n, d));
}
int mismatches32(std::int32_t n, std::int32_t d) {
    return (floor_div(n, d) != ref_floor(n, d)) + (ceil_div(n, d) != ref_ceil(n, d)) +
           (round_half_up_div(n, d) != ref_half_up(n, d)) + (round_half_away_div(n, d) != ref_half_away(n, d));
}

const std::int64_t edges64[] = {0, 1, -1, 2, -2, 3, -3, 5, -5, 0x7FFF, -0x8000, 0xFFFF, 0x10000, -0x10000,
                                INT32_MAX, INT32_MIN, std::int64_t(INT32_MAX) + 1, std::int64_t(INT32_MIN) - 1,
                                0xFFFFFFFF, 0x100000000, -0x100000000, INT64_MAX, INT64_MIN, INT64_MAX - 1,
                                INT64_MIN + 1, 1000000007, -1000000007, std::int64_t(1) << 62};

// The int32 overload must be the one chosen for two int32 operands, the int64 one for anything else.
static_assert(std::is_same_v<decltype(floor_div(std::int32_t(1), std::int32_t(1))), std::int32_t>);
static_assert(std::is_same_v<decltype(floor_div(std::int64_t(1), 2)), std::int64_t>);
static_assert(floor_div(-7, 2) == -4 && ceil_div(-7, 2) == -3 && round_half_up_div(-5, 2) == -2 &&
              round_half_away_div(-5, 2) == -3 && round_half_away_div(5, 2) == 3);

} // namespace

TEST(IntDiv, EveryInt16NumeratorBySmallDivisors) {
    int bad = 0;
    for (std::int32_t d = 1; d <= 256; ++d)
        for (std::int32_t n = -32768; n <= 32767; ++n) bad += mismatches32(n, d) + mismatches64(n, d);
    EXPECT_EQ(bad, 0);
}

TEST(IntDiv, EveryInt16DivisorByBoundaryNumerators) {
    int bad = 0;
    for (std::int32_t d = 1; d <= 32767; ++d)
        for (std::int64_t n : edges64) {
            bad += mismatches64(n, d);
            if (n >= INT32_MIN && n <= INT32_MAX) bad += mismatches32(static_cast<std::int32_t>(n), d);
            bad += mismatches64(n >> 20, d);  // mid-size numerators too
        }
    EXPECT_EQ(bad, 0);
}

TEST(IntDiv, BoundarySets) {
    for (std::int64_t n : edges64)
        for (std::int64_t d : edges64) {
            if (d <= 0) continue;
            EXPECT_EQ(mismatches64(n, d), 0) << n << " / " << d;
            if (n >= INT32_MIN && n <= INT32_MAX && d <= INT32_MAX) {
                EXPECT_EQ(mismatches32(static_cast<std::int32_t>(n), static_cast<std::int32_t>(d)), 0) << n << " / " << d;
            }
        }
}

// Every tie, both signs: n = (2k + 1) * d / 2 for even d.
TEST(IntDiv, Ties) {
    for (std::int64_t d : {std::int64_t(2), std::int64_t(4), std::int64_t(6), std::int64_t(256), std::int64_t(65536),
                           std::int64_t(0x40000000), std::int64_t(0x100000000)}) {
        for (std::int64_t k : {-3, -2, -1, 0, 1, 2}) {
            const std::int64_t n = (2 * k + 1) * (d / 2);
            EXPECT_EQ(round_half_up_div(n, d), k + 1) << n << " / " << d;
            EXPECT_EQ(round_half_away_div(n, d), k >= 0 ? k + 1 : k) << n << " / " << d;
        }
    }
}

// d <= 0 is a caller bug: defined as 0, no trap.
TEST(IntDiv, NonPositiveDivisorGivesZero) {
    for (std::int64_t n : edges64)
        for (std::int64_t d : {std::int64_t(0), std::int64_t(-1), INT64_MIN}) {
            EXPECT_EQ(floor_div(n, d), 0);
            EXPECT_EQ(ceil_div(n, d), 0);
            EXPECT_EQ(round_half_up_div(n, d), 0);
            EXPECT_EQ(round_half_away_div(n, d), 0);
        }
    EXPECT_EQ(floor_div(std::int32_t(INT32_MIN), std::int32_t(-1)), 0);
}

TEST(IntDiv, SeededSweep) {
    const std::uint64_t seed = q3d_test::sweep_seed("IntDiv.SeededSweep");
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 1000000; ++i) {
        const std::int64_t n = static_cast<std::int64_t>(rng()) >> (rng() % 64);
        std::int64_t d = static_cast<std::int64_t>(rng() >> 1) >> (rng() % 63);
        if (d == 0) d = 1;
        ASSERT_EQ(mismatches64(n, d), 0) << n << " / " << d << " seed " << seed;
        const std::int32_t n32 = static_cast<std::int32_t>(n >> 32), d32 = static_cast<std::int32_t>(d >> 32) | 1;
        if (d32 > 0) {
            ASSERT_EQ(mismatches32(n32, d32), 0) << n32 << " / " << d32 << " seed " << seed;
        }
    }
}

// divisor_u31 against the same reference.
namespace {
int divisor_mismatches(const divisor_u31& dv, std::int32_t n) {
    const auto f = dv.floor_divmod(n);
    const i128 a = dv.value();
    return (f.q != ref_floor(n, a)) + (f.r != n - ref_floor(n, a) * a);
}
int frac_mismatches(const divisor_u31& dv, std::uint32_t r, int k) {
    return dv.half_up_frac(r, k) != ref_half_up(i128(r) << k, dv.value());
}
const std::int32_t edges32[] = {0, 1, -1, 2, -2, 3, -3, 0x7FFF, -0x8000, 0xFFFF, -0xFFFF, 0x10000, 0x7FFFFFFF,
                                INT32_MIN, INT32_MIN + 1, 0x40000000, -0x40000000, 1000000007, -1000000007};
const int frac_bits[] = {1, 2, 15, 16, 17, 20, 23, 24};
} // namespace

TEST(DivisorU31, EveryInt16NumeratorAndEveryFraction) {
    int bad = 0;
    for (std::uint32_t a = 1; a <= 2048; ++a) {
        const divisor_u31 dv(a);
        for (std::int32_t n = -32768; n <= 32767; n += (a > 256 ? 7 : 1)) bad += divisor_mismatches(dv, n);
        for (std::int32_t n : edges32) bad += divisor_mismatches(dv, n);
        for (std::uint32_t r = 0; r < a; ++r)
            for (int k : frac_bits) bad += frac_mismatches(dv, r, k);
    }
    EXPECT_EQ(bad, 0);
}

TEST(DivisorU31, BoundaryDivisors) {
    std::vector<std::uint32_t> as = {0x7FFFFFFFu, 0x7FFFFFFEu, 0x40000001u, 1000000007u, 65535u, 65537u};
    for (int b = 0; b < 31; ++b) {
        as.push_back(1u << b);
        as.push_back((1u << b) + 1u);
        if (b > 0) as.push_back((1u << b) - 1u);
    }
    int bad = 0;
    for (std::uint32_t a : as) {
        const divisor_u31 dv(a);
        for (std::int32_t n : edges32) {
            bad += divisor_mismatches(dv, n);
            // n -+ a in 64 bits: only the neighbours that are int32 values of n's sign.
            for (std::int64_t m : {std::int64_t(n) - std::int64_t(a), std::int64_t(n) + std::int64_t(a)})
                if (m >= INT32_MIN && m <= INT32_MAX && (m < 0) == (n < 0))
                    bad += divisor_mismatches(dv, static_cast<std::int32_t>(m));
        }
        for (std::uint32_t r : {0u, 1u, a / 2u, a / 2u + 1u, a - 1u})
            if (r < a)
                for (int k : frac_bits) bad += frac_mismatches(dv, r, k);
    }
    EXPECT_EQ(bad, 0);
}

TEST(DivisorU31, SeededSweep) {
    const std::uint64_t seed = q3d_test::sweep_seed("DivisorU31.SeededSweep");
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 200000; ++i) {
        const std::uint32_t a = static_cast<std::uint32_t>(rng() >> (33 + rng() % 31)) | 1u;
        const divisor_u31 dv(a);
        const std::int32_t n = static_cast<std::int32_t>(static_cast<std::int64_t>(rng()) >> (32 + rng() % 32));
        const std::uint32_t r = static_cast<std::uint32_t>(rng() % a);
        const int k = 1 + static_cast<int>(rng() % 24);
        ASSERT_EQ(divisor_mismatches(dv, n), 0) << n << " / " << a << " seed " << seed;
        ASSERT_EQ(frac_mismatches(dv, r, k), 0) << r << " << " << k << " / " << a << " seed " << seed;
    }
}

// The Thumb-1 long multiply (16-bit halves) against the 64-bit product.
TEST(DivisorU31, ProductFromHalves) {
    const std::uint32_t edges[] = {0u, 1u, 2u, 0xFFFFu, 0x10000u, 0x10001u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu,
                                   0xFFFF0000u, 0x0000FFFFu, 0xDEADBEEFu};
    int bad = 0;
    auto check = [&](std::uint32_t x, std::uint32_t y) {
        const auto w = detail::mul_32x32_halves(x, y);
        const std::uint64_t p = std::uint64_t(x) * y;
        bad += (w.hi != static_cast<std::uint32_t>(p >> 32)) + (w.lo != static_cast<std::uint32_t>(p));
    };
    for (std::uint32_t x : edges)
        for (std::uint32_t y : edges) check(x, y);
    const std::uint64_t seed = q3d_test::sweep_seed("DivisorU31.ProductFromHalves");
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 1000000; ++i) check(static_cast<std::uint32_t>(rng()), static_cast<std::uint32_t>(rng() >> 17));
    EXPECT_EQ(bad, 0) << "seed " << seed;
}

// The 64/32 long division in base 2^16 against the 64-bit division: boundary divisors and dividends,
// then a seeded sweep (hi < d always: the quotient fits 32 bits).
TEST(DivisorU31, NormalizedLongDivision) {
    int bad = 0;
    auto check = [&](std::uint32_t hi, std::uint32_t lo, std::uint32_t d) {
        const std::uint64_t n = (std::uint64_t(hi) << 32) | lo;
        bad += detail::div_64_32_normalized(hi, lo, d) != static_cast<std::uint32_t>(n / d);
    };
    const std::uint32_t ds[] = {0x80000000u, 0x80000001u, 0x8000FFFFu, 0x80010000u, 0xFFFF0000u, 0xFFFF7FFFu,
                                0xFFFFFFFEu, 0xFFFFFFFFu, 0xC0000000u, 0xDEADBEEFu};
    const std::uint32_t words[] = {0u, 1u, 0xFFFFu, 0x10000u, 0x7FFFFFFFu, 0x80000000u, 0xFFFEFFFFu, 0xFFFFFFFFu};
    for (std::uint32_t d : ds) {
        for (std::uint32_t lo : words) {
            for (std::uint32_t hi : {0u, 1u, d / 2u, d - 2u, d - 1u}) check(hi, lo, d);
            for (std::uint32_t hi : words)
                if (hi < d) check(hi, lo, d);
        }
    }
    const std::uint64_t seed = q3d_test::sweep_seed("DivisorU31.NormalizedLongDivision");
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 2000000; ++i) {
        const std::uint32_t d = static_cast<std::uint32_t>(rng()) | 0x80000000u;
        const std::uint32_t hi = static_cast<std::uint32_t>(rng() % d), lo = static_cast<std::uint32_t>(rng());
        check(hi, lo, d);
    }
    EXPECT_EQ(bad, 0) << "seed " << seed;
}

// divisor_u31's multiplier by the long division: every divisor below 2^22, every power of two and its
// neighbours, the top of the range, against the 64-bit formula.
TEST(DivisorU31, ReciprocalEveryDivisorBelow2To22) {
    int bad = 0;
    auto check = [&](std::uint32_t a) {
        const int b = 32 - clz32(a);
        const std::uint32_t v = static_cast<std::uint32_t>(((std::uint64_t(1) << (31 + b)) - 1) / a);
        const int s = 32 - b;
        bad += detail::div_64_32_normalized(0x7FFFFFFFu, 0xFFFFFFFFu << s, a << s) != v;
        bad += detail::reciprocal_u31(a, b) != v;
    };
    for (std::uint32_t a = 1; a < (1u << 22); ++a) check(a);
    for (int p = 22; p < 31; ++p)
        for (std::uint32_t a : {(1u << p) - 1u, 1u << p, (1u << p) + 1u}) check(a);
    for (std::uint32_t a = 0x7FFFFFFFu - 4096u; a <= 0x7FFFFFFFu; ++a) check(a);
    EXPECT_EQ(bad, 0);
}
