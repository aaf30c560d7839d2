// Level (a)'s quick tests (shade/adaptive_whole.hpp) against the bound they stand in for,
// whole_triangle_error: the curvature form's upper test is never below whole_triangle_error's value,
// the lower test says "cannot fit" only where that value is above the budget, on random triangles (every shininess
// 2..1024 and 1, 1-3 directional lights from any side, saturating colours, 10-bit and recommended tables,
// budgets 1/256-64 LSB); the t^n tables' entries bound every t below them (nondecreasing); and the
// split bound's helpers (adaptive_split.hpp) against double: pow_up15 / pow_dn15 for every t and n,
// the enclosing radius of three normals, the chord gap of t^n through its midpoint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "q3d/shade/adaptive_whole.hpp"
#include "shade_test_util.hpp"

using namespace q3d;
using namespace q3d::shade;

namespace {

// Three unit q2_14 normals around a random direction, spread by up to ~0.3 rad.
template <class Rng>
void random_normals(Rng& rng, std::int32_t n[3][3]) {
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double spread = 0.3 * u(rng) * u(rng);
    const double base[3] = {g(rng), g(rng), g(rng)};
    for (int j = 0; j < 3; ++j) {
        double d[3];
        for (int c = 0; c < 3; ++c) d[c] = base[c] / std::sqrt(base[0] * base[0] + base[1] * base[1] + base[2] * base[2]) + g(rng) * spread;
        const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int c = 0; c < 3; ++c) n[j][c] = static_cast<std::int32_t>(std::lround(d[c] / l * 16384));
    }
}

} // namespace

TEST(ShadeAdaptiveWhole, QuickTestsAgreeWithTheFullBound) {
    std::mt19937 rng(shade_test::seed("QuickTestsAgreeWithTheFullBound"));
    long triangles = 0, full_fits = 0, upper_fits = 0, split_fits = 0, lower_cannot = 0;
    for (int n : {1, 2, 3, 5, 8, 16, 32, 64, 128, 256, 512, 1024}) {
        for (int scene_i = 0; scene_i < 40; ++scene_i) {
            shade_test::random_scene sc;
            shade_test::make_random_scene(rng, n, false, sc, false);
            const eval_noise e{3, 3, table_error15(n, sc.spec.bits())};
            for (std::uint32_t budget : {1u, 8u, 15u, 128u, 256u, 1024u, 4096u, 16384u}) {  // below 16: the fixed term alone is over
                whole_tests<4> wt;
                wt.prepare(sc.lt, true, e, budget);
                for (int t = 0; t < 40; ++t) {
                    std::int32_t nv[3][3];
                    random_normals(rng, nv);
                    const std::int32_t* np[3] = {nv[0], nv[1], nv[2]};
                    whole_geometry<4> g;
                    ASSERT_TRUE(measure_whole(sc.lt, np, g));
                    const std::uint64_t full = whole_triangle_error(sc.lt, true, e, np);
                    const std::uint64_t upper = wt.upper_error(sc.lt, g), level = wt.level_error(sc.lt, g);
                    const bool fits = full <= budget, lo = wt.cannot_fit(sc.lt, g);
                    ++triangles;
                    full_fits += fits;
                    upper_fits += upper <= budget;
                    split_fits += level <= budget && upper > budget;
                    lower_cannot += lo;
                    ASSERT_GE(upper, full) << "n " << n << " scene " << scene_i << " budget " << budget << " normals "
                                           << nv[0][0] << "," << nv[0][1] << "," << nv[0][2] << " " << nv[1][0] << ","
                                           << nv[1][1] << "," << nv[1][2] << " " << nv[2][0] << "," << nv[2][1] << ","
                                           << nv[2][2];
                    ASSERT_FALSE(lo && fits) << "n " << n << " scene " << scene_i << " budget " << budget;
                    // fits(): whatever the curvature form's upper bound accepts, and only what level_error does.
                    const bool accepted = wt.fits(sc.lt, g);
                    ASSERT_TRUE(upper > budget || accepted);
                    ASSERT_TRUE(level <= budget || !accepted);
                    ASSERT_LE(level, upper);
                }
            }
        }
    }
    std::printf("%ld triangles: the full bound fits %ld, the upper test accepts %ld (%.1f %%), the split bound "
                "%ld more, the lower test rejects %ld\n",
                triangles, full_fits, upper_fits, 100.0 * double(upper_fits) / double(full_fits ? full_fits : 1),
                split_fits, lower_cannot);
    EXPECT_GT(upper_fits, full_fits / 2);  // the upper test is not so loose that it never decides
}

// spec_powers (16-bit powers of t at t = b / 64) gives exactly the terms the quick tests and the
// shader's lower bound used to keep in 32-bit tables, for every shininess 1..1024 and entry b.
TEST(ShadeAdaptiveWhole, PowersGiveTheTermsExactly) {
    spec_powers pw;
    for (int n = 1; n <= 1024; ++n) {
        pw.prepare(n);
        const auto un = static_cast<std::uint32_t>(n);
        for (std::uint32_t b = 0; b <= 64; ++b) {
            const std::uint64_t t15 = std::uint64_t(b) * 512u;
            ASSERT_EQ(pw.curvature_lo(b), spec_curvature15(t15, n, true, false)) << "n " << n << " b " << b;
            ASSERT_EQ(pw.up(1, b), shade::detail::pow_up15(t15, un - 1)) << "n " << n << " b " << b;
            ASSERT_EQ(pw.up(2, b), shade::detail::pow_up15(t15, un)) << "n " << n << " b " << b;
            if (n >= 2) {
                ASSERT_EQ(pw.up(0, b), shade::detail::pow_up15(t15, un - 2)) << "n " << n << " b " << b;
            }
            const std::uint64_t p2 = n >= 2 ? pw.up(0, b) : 0;
            ASSERT_EQ(shade::detail::spec_curvature_over_bin_of(b, un, p2, pw.up(1, b)),
                      shade::detail::spec_curvature_over_bin(b, un)) << "n " << n << " b " << b;
        }
    }
}

// The tables (whole_tests::prepare) hold, at entry b, a value at least the full bound's at every t15
// of the bin (512 (b - 1), 512 b]: every t15 in 0..32768 (and the clamped 32769..32774) for a set of
// shininesses, each of the three terms.
TEST(ShadeAdaptiveWhole, TableEntriesBoundTheirBins) {
    for (std::uint32_t n : {2u, 3u, 4u, 5u, 7u, 8u, 16u, 31u, 32u, 33u, 64u, 100u, 128u, 255u, 256u, 512u, 1000u, 1024u}) {
        for (std::uint32_t t15 = 0; t15 <= 32774; ++t15) {
            const std::uint32_t b = t15 >= 32768 ? 64u : (t15 + 511) >> 9;
            const std::uint64_t c = spec_curvature15(t15, int(n), true, true);
            ASSERT_LE(c, shade::detail::spec_curvature_over_bin(b, n)) << "n " << n << " t15 " << t15;
            ASSERT_LE(shade::detail::pow_up15(t15, n - 1), shade::detail::pow_up15(b * 512u, n - 1)) << "n " << n << " t15 " << t15;
            ASSERT_LE(shade::detail::pow_up15(t15, n), shade::detail::pow_up15(b * 512u, n)) << "n " << n << " t15 " << t15;
        }
    }
}

// pow_up15 (and so pow_unit_int) is nondecreasing in t for every exponent the tables use: every
// t15 in 0..32768 and every n in 0..1024.
TEST(ShadeAdaptiveWhole, PowerUpIsNondecreasingInT) {
    for (std::uint32_t n = 0; n <= 1024; ++n) {
        std::uint64_t last = 0;
        for (std::uint32_t t15 = 0; t15 <= 32768; ++t15) {
            const std::uint64_t p = shade::detail::pow_up15(t15, n);
            ASSERT_GE(p, last) << "n " << n << " t15 " << t15;
            last = p;
        }
    }
}

// pow_dn15 (adaptive_split.hpp) is a lower bound of t^n for every t15 in 0..32768 and n in 0..1024
// (against double), as pow_up15 is an upper one.
TEST(ShadeAdaptiveWhole, PowerDownIsALowerBound) {
    for (std::uint32_t n = 0; n <= 1024; ++n) {
        for (std::uint32_t t15 = 0; t15 <= 32768; ++t15) {
            const double exact = std::pow(double(t15) / 32768.0, double(n)) * 32768.0;
            ASSERT_LE(double(shade::detail::pow_dn15(t15, n)), exact) << "n " << n << " t15 " << t15;
            ASSERT_GE(double(shade::detail::pow_up15(t15, n)), exact) << "n " << n << " t15 " << t15;
        }
    }
}

namespace {

// The largest sum_{i<j} l_i l_j e_ij over the simplex, from the squared edge lengths: the square of
// the smallest circle around the three points (half the longest edge, or the circumradius when the
// triangle is acute).
double enclosing_exact(const std::int32_t e2[3]) {
    double s[3] = {double(e2[0]), double(e2[1]), double(e2[2])};
    std::sort(s, s + 3);
    const double x = s[0], y = s[1], z = s[2];
    if (x + y <= z) return z / 4;
    return x * y * z / (2 * (x * y + y * z + z * x) - x * x - y * y - z * z);
}

} // namespace

// enclosing_radius2 (adaptive_split.hpp) against the exact value on random normal triangles (the split
// bound's |N|min comes from it), on a barycentric grid (the value is the maximum there), and on the
// special shapes: no spread, equilateral (Jung's z / 3), right (z / 4).
TEST(ShadeAdaptiveWhole, EnclosingRadiusBoundsTheBarycentricSum) {
    std::mt19937 rng(shade_test::seed("EnclosingRadiusBoundsTheBarycentricSum"));
    double worst_over = 0;
    int acute = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        std::int32_t n[3][3];
        random_normals(rng, n);
        auto d2 = [&](int i, int j) {
            std::int32_t s = 0;
            for (int c = 0; c < 3; ++c) s += (n[i][c] - n[j][c]) * (n[i][c] - n[j][c]);
            return s;
        };
        const std::int32_t e2[3] = {d2(1, 2), d2(0, 2), d2(0, 1)};
        if (std::max({e2[0], e2[1], e2[2]}) >= (1 << 28)) continue;
        const double exact = enclosing_exact(e2);
        const double got = double(shade::detail::enclosing_radius2(e2));
        ASSERT_GE(got, exact - 1e-6) << "trial " << trial;
        if (exact > 1000) worst_over = std::max(worst_over, got / exact - 1);
        acute += std::max({e2[0], e2[1], e2[2]}) * 2 < e2[0] + e2[1] + e2[2];
        if (trial < 200) {  // the exact value is the maximum of the sum (grid of barycentrics)
            double most = 0;
            for (int a = 0; a <= 60; ++a)
                for (int b = 0; a + b <= 60; ++b) {
                    const double l0 = a / 60.0, l1 = b / 60.0, l2 = 1 - l0 - l1;
                    most = std::max(most, l1 * l2 * e2[0] + l0 * l2 * e2[1] + l0 * l1 * e2[2]);
                }
            ASSERT_LE(most, exact * (1 + 1e-9) + 1e-6) << "trial " << trial;
            ASSERT_GE(most, exact * 0.99) << "trial " << trial;
        }
    }
    std::printf("enclosing_radius2: 20000 random triangles (%d acute), worst excess over the exact radius^2 %.2f %%\n",
                acute, 100 * worst_over);
    EXPECT_LE(worst_over, 1.0 / 47 + 1e-6);  // one sixteenth of t: 1 / (64 - j)
    const std::int32_t none[3] = {0, 0, 0}, equal[3] = {3 << 20, 3 << 20, 3 << 20}, right[3] = {9 << 18, 16 << 18, 25 << 18};
    EXPECT_EQ(shade::detail::enclosing_radius2(none), 0);
    EXPECT_EQ(shade::detail::enclosing_radius2(equal), 1 << 20);
    EXPECT_EQ(shade::detail::enclosing_radius2(right), (25 << 18) / 4);
}

// chord_gap_by_halves (adaptive_split.hpp): never below the exact largest gap between the chord of
// max(0, t)^n over [lo, hi] and the function (the stationary point of chord - t^n, and t = 0 when lo
// < 0), for shininesses 2..1024 and random ranges; and how much it saves over the one-piece bound.
TEST(ShadeAdaptiveWhole, ChordGapByHalvesBoundsTheGap) {
    std::mt19937 rng(shade_test::seed("ChordGapByHalvesBoundsTheGap"));
    std::uniform_int_distribution<std::int32_t> hi_of(1, 32768), width(1, 8192);
    double sum_ratio = 0;
    int counted = 0;
    for (std::uint32_t n : {2u, 3u, 5u, 8u, 16u, 32u, 64u, 128u, 256u, 512u, 1024u}) {
        for (int trial = 0; trial < 4000; ++trial) {
            const std::int32_t hi = hi_of(rng), lo = hi - width(rng);
            const double a = lo / 32768.0, b = hi / 32768.0, nn = double(n);
            auto h = [&](double t) { return t > 0 ? std::pow(t, nn) : 0.0; };
            const double m = (h(b) - h(a)) / (b - a);
            auto gap = [&](double t) { return h(a) + m * (t - a) - h(t); };
            double exact = std::max(0.0, gap(std::max(a, 0.0)));
            const double ts = std::pow(m / nn, 1.0 / (nn - 1));
            if (ts > a && ts < b) exact = std::max(exact, gap(ts));
            const std::uint64_t h_hi = shade::detail::pow_up15(std::uint64_t(hi), n);
            const std::uint64_t curv = std::uint64_t(n) * (n - 1) * shade::detail::pow_up15(std::uint64_t(hi), n - 2);
            const std::uint64_t got = shade::detail::chord_gap_by_halves(lo, hi, h_hi, curv, n);
            ASSERT_GE(double(got), exact * 32768.0) << "n " << n << " lo " << lo << " hi " << hi;
            const double range = hi - lo, one_piece = std::ceil(range * range * double(curv) / 8589934592.0);
            if (one_piece > 64) {
                sum_ratio += double(got) / one_piece;
                ++counted;
            }
        }
    }
    std::printf("chord_gap_by_halves: 44000 ranges, on average %.2f of the one-piece bound (%d ranges where it exceeds 64 / 32768)\n",
                sum_ratio / counted, counted);
}
