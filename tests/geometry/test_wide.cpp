// The 64-bit helpers of the geometry stage vs exact references.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "q3d/geometry/wide.hpp"
#include "q3d/math/isqrt.hpp"
#include "q3d/math/recip.hpp"
#include "geo_seed.hpp"

using namespace q3d;

TEST(GeometryWide, NormalizeWideWithinOneLsb) {
    const std::uint32_t seed = geo_test::seed("GeometryWide.NormalizeWide");
    std::mt19937_64 rng(seed);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const int shift = static_cast<int>(rng() % 62);
        const std::int64_t lim = std::int64_t(1) << shift;
        auto r = [&] { return static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(2 * lim)) - lim; };
        const std::int64_t v[3] = {r(), r(), r()};
        std::int32_t out[3]{};
        const bool ok = geo::normalize_wide(v[0], v[1], v[2], 14, out);
        if (v[0] == 0 && v[1] == 0 && v[2] == 0) {
            EXPECT_FALSE(ok);
            continue;
        }
        ASSERT_TRUE(ok);
        const double len = std::sqrt(double(v[0]) * double(v[0]) + double(v[1]) * double(v[1]) + double(v[2]) * double(v[2]));
        for (int k = 0; k < 3; ++k) {
            const double ref = double(v[k]) / len * 16384.0;
            worst = std::fmax(worst, std::fabs(ref - out[k]));
            ASSERT_LE(std::fabs(ref - out[k]), 1.0) << v[0] << " " << v[1] << " " << v[2] << " seed " << seed;
            ASSERT_LE(std::abs(out[k]), 16384);
        }
    }
    std::printf("normalize_wide q2_14: worst error %.3f LSB\n", worst);
}

TEST(GeometryWide, BitLengthCountsSignificantBits) {
    EXPECT_EQ(geo::bit_length(0), 0);
    for (int b = 0; b < 63; ++b) {
        const std::int64_t p = std::int64_t(1) << b;
        EXPECT_EQ(geo::bit_length(p), b + 1);
        EXPECT_EQ(geo::bit_length(-p), b + 1);
        EXPECT_EQ(geo::bit_length(p + (p - 1)), b + 1);
        if (b > 0) {
            EXPECT_EQ(geo::bit_length(p - 1), b);
        }
    }
    EXPECT_EQ(geo::bit_length(INT64_MAX), 63);
}

TEST(GeometryWide, SplitDepthRatioIsTheRoundedDivision) {
    const std::uint32_t seed = geo_test::seed("GeometryWide.DepthRatio");
    std::mt19937_64 rng(seed);
    const auto check = [](std::int32_t z, std::int32_t w) {
        ASSERT_EQ(geo::depth_ratio_split(z, w), round_half_up_div(std::int64_t(z) * 65535, std::int64_t(w)))
            << z << " / " << w;
    };
    for (std::int32_t w = 1; w <= 300; ++w)
        for (std::int32_t z = 0; z <= w; ++z) check(z, w);
    for (const std::int32_t w : {INT32_MAX, INT32_MAX - 1, 1 << 30, (1 << 30) + 1, 65535, 65536, 131071})
        for (const std::int32_t z : {0, 1, w / 2, w / 2 + 1, w - 1, w}) check(z, w);
    for (int i = 0; i < 1000000; ++i) {
        const std::int32_t w = 1 + static_cast<std::int32_t>(rng() % INT32_MAX);
        check(static_cast<std::int32_t>(rng() % (std::uint64_t(w) + 1)), w);
    }
}

namespace {

// The rounded, saturated row of transform_point in 64 bits: the reference of dot_32x16_q14_split.
std::int32_t row_q14_wide(const std::int32_t a[3], const std::int16_t b[3], std::int32_t t) {
    const std::int64_t s = std::int64_t(a[0]) * b[0] + std::int64_t(a[1]) * b[1] + std::int64_t(a[2]) * b[2] +
                           std::int64_t(t) * 16384;
    return geo::sat32(detail::shr_round(s, 14));
}

const std::int32_t edges32[] = {INT32_MIN, INT32_MIN + 1, -(1 << 30), -65537, -65536, -65535, -16385, -16384, -8193,
                                -8192, -1, 0, 1, 8191, 8192, 16383, 16384, 65535, 65536, 1 << 30, INT32_MAX - 1, INT32_MAX};
const std::int16_t edges16[] = {INT16_MIN, INT16_MIN + 1, -16384, -8192, -1, 0, 1, 8192, 16384, INT16_MAX};

} // namespace

TEST(GeometryWide, SplitRoundedRowIsTheWideRow) {
    const std::uint32_t seed = geo_test::seed("GeometryWide.SplitRoundedRow");
    std::mt19937_64 rng(seed);
    for (const std::int32_t a : edges32)
        for (const std::int16_t b : edges16)
            for (const std::int32_t t : {INT32_MIN, -1, 0, 1, 8192, INT32_MAX}) {
                const std::int32_t row[3] = {a, a, a}, row1[3] = {a, 0, a == INT32_MIN ? INT32_MAX : -a};  // -INT32_MIN overflows
                const std::int16_t p[3] = {b, b, b};
                ASSERT_EQ(geo::dot_32x16_q14_split(row, p, t), row_q14_wide(row, p, t)) << a << " " << b << " " << t;
                ASSERT_EQ(geo::dot_32x16_q14_split(row1, p, t), row_q14_wide(row1, p, t)) << a << " " << b << " " << t;
            }
    for (int i = 0; i < 1000000; ++i) {
        // Random magnitudes (so that saturation, ties and small values all occur).
        const auto r32 = [&] { return static_cast<std::int32_t>(static_cast<std::int64_t>(rng()) >> (rng() % 40)); };
        const std::int32_t row[3] = {r32(), r32(), r32()};
        const std::int16_t p[3] = {static_cast<std::int16_t>(rng()), static_cast<std::int16_t>(rng()),
                                   static_cast<std::int16_t>(rng())};
        const std::int32_t t = r32();
        ASSERT_EQ(geo::dot_32x16_q14_split(row, p, t), row_q14_wide(row, p, t)) << "seed " << seed << " i " << i;
        ASSERT_EQ(geo::dot_32x16_q14(row, p, t), row_q14_wide(row, p, t)) << "seed " << seed << " i " << i;
        // t chosen so that the row lands within a few hundred of +-2^31 (where the 32-bit test hands over).
        const std::int64_t v0 = row_q14_wide(row, p, 0);
        const std::int64_t target = (i % 2 ? std::int64_t(INT32_MAX) : std::int64_t(INT32_MIN)) +
                                    static_cast<std::int64_t>(rng() % 601) - 300;
        const std::int64_t t2 = target - v0;
        if (t2 < INT32_MIN || t2 > INT32_MAX) continue;
        const std::int32_t tt = static_cast<std::int32_t>(t2);
        ASSERT_EQ(geo::dot_32x16_q14_split(row, p, tt), row_q14_wide(row, p, tt)) << "seed " << seed << " i " << i;
    }
}

// The usual-row path of dot_32x16_q14_split (every a_i in [-2^21, 2^21), |t| <= 2^30) and its
// edges: a_i at and beyond the range's ends, t at and beyond +-2^30.
TEST(GeometryWide, SplitRoundedUsualRowIsTheWideRow) {
    const std::uint32_t seed = geo_test::seed("GeometryWide.SplitUsualRow");
    std::mt19937_64 rng(seed);
    const std::int32_t ends[] = {-(1 << 21) - 1, -(1 << 21), -(1 << 21) + 1, -65537, -65536, -1, 0, 1, 65536, 65537,
                                 (1 << 21) - 1, 1 << 21};
    const std::int32_t ts[] = {INT32_MIN, -(1 << 30) - 1, -(1 << 30), -(1 << 30) + 1, 0, (1 << 30) - 1, 1 << 30,
                               (1 << 30) + 1, INT32_MAX};
    for (const std::int32_t a : ends)
        for (const std::int32_t a2 : ends)
            for (const std::int16_t b : edges16)
                for (const std::int32_t t : ts) {
                    const std::int32_t row[3] = {a, a2, a};
                    const std::int16_t p[3] = {b, b, static_cast<std::int16_t>(-1 - b)};
                    ASSERT_EQ(geo::dot_32x16_q14_split(row, p, t), row_q14_wide(row, p, t)) << a << " " << a2 << " " << b << " " << t;
                    const bool in = a >= -(1 << 21) && a < (1 << 21) && a2 >= -(1 << 21) && a2 < (1 << 21) &&
                                    t >= -(1 << 30) && t <= (1 << 30);
                    ASSERT_EQ(geo::row_is_small(row, t), in) << a << " " << a2 << " " << t;
                }
    int small = 0;
    for (int i = 0; i < 1000000; ++i) {
        const std::int32_t span = i % 2 ? (1 << 21) + 2 : 65538;  // the whole range, or near 1.0
        const auto ra = [&] { return static_cast<std::int32_t>(rng() % (2 * span + 1)) - span; };
        const std::int32_t row[3] = {ra(), ra(), ra()};
        const std::int16_t p[3] = {static_cast<std::int16_t>(rng()), static_cast<std::int16_t>(rng()),
                                   static_cast<std::int16_t>(rng())};
        const std::int32_t t = static_cast<std::int32_t>(static_cast<std::int64_t>(rng()) >> (32 + rng() % 32));
        ASSERT_EQ(geo::dot_32x16_q14_split(row, p, t), row_q14_wide(row, p, t)) << "seed " << seed << " i " << i;
        if (geo::row_is_small(row, t)) {
            ++small;
            ASSERT_EQ(geo::dot_32x16_q14_small(row, p, t), row_q14_wide(row, p, t)) << "seed " << seed << " i " << i;
        }
    }
    EXPECT_GT(small, 400000) << "the sweep should mostly hit the small path";
}

TEST(GeometryWide, ShiftToInt32IsTheWideShift) {
    const std::uint32_t seed = geo_test::seed("GeometryWide.ShiftToInt32");
    std::mt19937_64 rng(seed);
    for (int s = 0; s <= 32; ++s)  // the extremes of each shift: INT32_MIN, INT32_MAX and the bits below
        for (const std::int64_t v : {std::int64_t(INT32_MIN) * (std::int64_t(1) << s),
                                     std::int64_t(INT32_MAX) * (std::int64_t(1) << s) + ((std::int64_t(1) << s) - 1),
                                     std::int64_t(-1), std::int64_t(0), std::int64_t(1) << s, -(std::int64_t(1) << s)}) {
            if ((v >> s) < INT32_MIN || (v >> s) > INT32_MAX) continue;
            ASSERT_EQ(geo::shr_to_int32(v, s), static_cast<std::int32_t>(v >> s)) << v << " >> " << s;
        }
    for (int i = 0; i < 1000000; ++i) {
        const int s = static_cast<int>(rng() % 63);
        const std::int64_t v = static_cast<std::int64_t>(rng()) >> (rng() % 64);
        if ((v >> s) < INT32_MIN || (v >> s) > INT32_MAX) continue;
        ASSERT_EQ(geo::shr_to_int32(v, s), static_cast<std::int32_t>(v >> s)) << v << " >> " << s << " seed " << seed;
    }
}

TEST(GeometryWide, SplitSquaresAndRoundedProductsAreExact) {
    const std::uint32_t seed = geo_test::seed("GeometryWide.SplitSquares");
    std::mt19937_64 rng(seed);
    const auto squares = [](const std::int32_t c[3]) {
        return static_cast<std::uint32_t>((std::uint64_t(std::int64_t(c[0]) * c[0]) + std::uint64_t(std::int64_t(c[1]) * c[1]) +
                                           std::uint64_t(std::int64_t(c[2]) * c[2])) >> 30);
    };
    const auto rounded = [](std::int32_t c, std::uint32_t m, int sh) {
        return static_cast<std::int32_t>((std::int64_t(c) * m + (std::int64_t(1) << (sh - 1))) >> sh);
    };
    const std::int32_t lim = (1 << 30) - 1;
    const std::int32_t cs[] = {-lim, -lim + 1, -(1 << 29), -65537, -65536, -32769, -32768, -1, 0, 1, 32767, 32768,
                               65535, 65536, 1 << 29, lim - 1, lim};
    for (const std::int32_t a : cs)
        for (const std::int32_t b : cs) {
            const std::int32_t c[3] = {a, b, a};
            ASSERT_EQ(geo::sum_squares_hi30(c), squares(c)) << a << " " << b;
            for (const std::uint32_t m : {0u, 1u, 32767u, 32768u, 32769u, 65534u, 65535u})
                for (int sh = 16; sh <= 32; ++sh) ASSERT_EQ(geo::mul_round_shift_split(a, m, sh), rounded(a, m, sh)) << a << " " << m << " " << sh;
        }
    for (int i = 0; i < 1000000; ++i) {
        const auto r = [&] { return static_cast<std::int32_t>(static_cast<std::int64_t>(rng() % (2ull * lim + 1)) - lim) >> (rng() % 31); };
        const std::int32_t c[3] = {r(), r(), r()};
        ASSERT_EQ(geo::sum_squares_hi30(c), squares(c)) << "seed " << seed << " i " << i;
        const std::uint32_t m = static_cast<std::uint32_t>(rng() % 65536);
        const int sh = 16 + static_cast<int>(rng() % 17);
        ASSERT_EQ(geo::mul_round_shift_split(c[0], m, sh), rounded(c[0], m, sh)) << "seed " << seed << " i " << i;
    }
}

TEST(GeometryWide, SplitSquareRootAndFractionAreExact) {
    const std::uint32_t seed = geo_test::seed("GeometryWide.SplitSqrt");
    std::mt19937_64 rng(seed);
    const auto sqrt_ok = [](std::uint64_t s) { ASSERT_EQ(geo::isqrt62_split(s), isqrt64(s)) << s; };
    for (std::uint64_t s = 0; s < 100000; ++s) sqrt_ok(s);
    for (int b = 0; b < 31; ++b)  // squares, their neighbours and the range's end
        for (const std::uint64_t r : {(std::uint64_t(1) << b) - 1, std::uint64_t(1) << b, (std::uint64_t(1) << b) + 1,
                                      (std::uint64_t(3) << b) / 2, (std::uint64_t(1) << 31) - 1}) {
            if (r * r >= (std::uint64_t(1) << 62)) continue;
            for (const std::uint64_t s : {r * r - (r > 0 ? 1 : 0), r * r, r * r + 1, r * r + 2 * r, r * r + 2 * r + 1})
                if (s < (std::uint64_t(1) << 62)) sqrt_ok(s);
        }
    sqrt_ok((std::uint64_t(1) << 62) - 1);
    const auto frac_ok = [](std::uint32_t n, std::uint32_t d) {
        ASSERT_EQ(geo::unit_fraction14_split(n, d), static_cast<std::uint32_t>(div_round_s64(std::int64_t(n) << 14, d)))
            << n << " / " << d;
    };
    for (std::uint32_t d = 1; d <= 300; ++d)
        for (std::uint32_t n = 0; n <= d; ++n) frac_ok(n, d);
    for (const std::uint32_t d : {0x7FFFFFFFu, 0x7FFFFFFEu, 1u << 30, (1u << 29) + 1, 1u << 29, 3u << 28})
        for (const std::uint32_t n : {0u, 1u, d / 2, d / 2 + 1, d / 3, d - 1, d}) frac_ok(n, d);
    for (int i = 0; i < 1000000; ++i) {
        const std::uint64_t s = rng() >> (2 + rng() % 62);
        sqrt_ok(s);
        const std::uint32_t d = 1 + static_cast<std::uint32_t>(rng() % INT32_MAX);
        frac_ok(static_cast<std::uint32_t>(rng() % (std::uint64_t(d) + 1)), d);
        const std::int32_t lim = (1 << 30) - 1;
        const auto r = [&] { return static_cast<std::int32_t>(static_cast<std::int64_t>(rng() % (2ull * lim + 1)) - lim) >> (rng() % 31); };
        const std::int32_t c[3] = {r(), r(), r()};
        const std::uint64_t ref = std::uint64_t(std::int64_t(c[0]) * c[0]) + std::uint64_t(std::int64_t(c[1]) * c[1]) +
                                  std::uint64_t(std::int64_t(c[2]) * c[2]);
        ASSERT_EQ(geo::sum_squares_split(c), ref) << "seed " << seed << " i " << i;
        if (HasFatalFailure()) {
            std::printf("seed %u\n", seed);
            return;
        }
    }
}
