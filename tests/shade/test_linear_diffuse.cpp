// tests/shade/test_linear_diffuse.cpp - the 3x3 diffuse form (shade/linear_diffuse.hpp) against the
// per-light form it stands in for: within linear_diffuse_error_q8 wherever every light is lit, at the
// overflow limit, and the per-triangle test that every light is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "q3d/shade/linear_diffuse.hpp"
#include "shade_test_util.hpp"

using namespace q3d;
using namespace q3d::shade;
using shade_test::make_random_scene;
using shade_test::random_scene;

namespace {

constexpr unsigned F = feature_specular;

// Every light lit at n (the per-light form's max(0, .) and gate do not act).
template <int M>
bool all_lit(const lighting<M>& lt, q3d::detail::unit_i32 n) {
    for (int i = 0; i < lt.dir_count; ++i)
        if (shade::detail::dot_i32(n, shade::detail::widen(lt.dir[i].l)) < (1 << 24))  // N.L >= 1/16:
            return false;  // where lit_everywhere holds, the specular gate is open too
    return true;
}

// |linear - per light| per channel at n over that channel's bound (linear_diffuse_error16): the
// worst ratio; > 1 fails.
template <unsigned Fs, int M>
double deviation(const lighting<M>& lt, const linear_lighting<M>& ll, const pixel_lighting<M>& pl,
                 q3d::detail::unit_i32 n) {
    const rgb_intensity a = light_sum_linear<Fs>(ll, n), b = light_sum_px<Fs>(pl, n);
    const std::uint32_t la[3] = {a.r, a.g, a.b}, lb[3] = {b.r, b.g, b.b};
    double worst = 0;
    for (int c = 0; c < 3; ++c) {
        const std::uint32_t d = la[c] > lb[c] ? la[c] - lb[c] : lb[c] - la[c];
        worst = std::max(worst, double(d) / linear_diffuse_error16(lt, c));
    }
    return worst;
}

q3d::detail::unit_i32 random_unit(std::mt19937& rng) {
    std::uniform_int_distribution<int> c(-32767, 32767);
    return shade::detail::widen(normalize_n(c(rng), c(rng), c(rng)));
}

} // namespace

// Random scenes of 2-3 directional lights (any colours, saturating ones included), random unit
// normals lit by every light: the deviation within the bound. Prints the worst ratio.
TEST(LinearDiffuse, WithinItsBoundWhereEveryLightIsLit) {
    std::mt19937 rng(shade_test::seed("LinearDiffuse.WithinItsBoundWhereEveryLightIsLit"));
    double worst_ratio = 0;
    int scenes = 0, points = 0;
    while (scenes < 200) {
        random_scene sc;
        make_random_scene(rng, 1 + static_cast<int>(rng() % 256), false, sc, false);
        if (sc.lt.dir_count < 2) continue;
        ++scenes;
        ASSERT_TRUE(linear_diffuse_fits(sc.lt));
        const linear_lighting<4> ll = linear_lighting_of(sc.lt, sc.spec, 0);
        const pixel_lighting<4> pl = pixel_lighting_of(sc.lt, sc.spec, 0);
        for (int t = 0; t < 2000; ++t) {
            const q3d::detail::unit_i32 n = random_unit(rng);
            if (!all_lit(sc.lt, n)) continue;
            ++points;
            const double r = deviation<F>(sc.lt, ll, pl, n);
            ASSERT_LE(r, 1.0) << "scene " << scenes << " n " << n.x << " " << n.y << " " << n.z;
            worst_ratio = std::max(worst_ratio, r);
        }
    }
    std::printf("linear diffuse: %d scenes, %d lit normals, worst deviation / bound = %.3f\n", scenes, points,
                worst_ratio);
    EXPECT_GT(points, 10000);
}

// The extremes: eight white lights at full colour (the sum of kd near the fit limit), pairwise less
// than 90 degrees apart, so every light is lit along every other: normals along each light and next
// to it, where the per-light form clamps d at 1.0, and random ones. The 3x3 form stays within its
// bound per channel, with no overflow (UBSan in CI).
TEST(LinearDiffuse, EightFullLightsAtTheLimit) {
    light_set<8> ls;
    const double dirs[8][3] = {{0, 0, 1},  {1, 0, 3},   {-1, 0, 3}, {0, 1, 3},
                               {0, -1, 3}, {1, 1, 4}, {-1, -1, 4}, {1, -1, 5}};
    for (const auto& d : dirs) {
        light l;
        l.vector = shade_test::v16(d[0], d[1], d[2]);
        l.color = {255, 255, 255};
        ASSERT_TRUE(ls.add(l));
    }
    material m;
    m.ambient = {0, 0, 0};
    m.diffuse = {255, 255, 255};
    m.specular = {0, 0, 0};
    lighting<8> lt;
    ASSERT_EQ(prepare(ls, m, 12, lt), status::ok);
    ASSERT_TRUE(linear_diffuse_fits(lt));
    std::vector<std::uint16_t> storage(specular_table::entries_for(10), 0);
    specular_table spec;
    ASSERT_EQ(prepare_specular(spec, storage.data(), storage.size(), 10, 1), status::ok);
    const linear_lighting<8> ll = linear_lighting_of(lt, spec, 0);
    const pixel_lighting<8> pl = pixel_lighting_of(lt, spec, 0);
    double worst = 0;
    int clamped = 0, lit = 0;  // normals where some light's d is clamped at 1.0; normals lit by all
    auto check = [&](q3d::detail::unit_i32 n) {
        if (!all_lit(lt, n)) return;
        ++lit;
        for (int i = 0; i < 8; ++i)
            clamped += shade::detail::dot_i32(n, shade::detail::widen(lt.dir[i].l)) + 4096 >= (1 << 28) ? 1 : 0;
        worst = std::max(worst, deviation<0u>(lt, ll, pl, n));
    };
    for (int i = 0; i < 8; ++i) {
        const vec3_n& l = lt.dir[i].l;
        for (int dx = -2; dx <= 2; ++dx)
            for (int dy = -2; dy <= 2; ++dy)
                for (int dz = -2; dz <= 2; ++dz)
                    check(shade::detail::widen(normalize_n(l.x.raw() + dx, l.y.raw() + dy, l.z.raw() + dz)));
    }
    std::mt19937 rng(shade_test::seed("LinearDiffuse.EightFullLightsAtTheLimit"));
    for (int t = 0; t < 200000; ++t) check(random_unit(rng));
    std::printf("eight full lights: %d lit normals (%d clamped d), worst deviation / bound = %.3f\n", lit, clamped,
                worst);
    EXPECT_LE(worst, 1.0);
    EXPECT_GT(clamped, 0);  // the clamp term of the bound was exercised
}

// The fit limit itself: a kd sum of 2^19 - 2^10 on a channel fits, one more does not.
TEST(LinearDiffuse, FitsUpToItsLimitExactly) {
    lighting<8> lt;
    lt.dir_count = 8;
    for (int i = 0; i < 8; ++i)
        for (int c = 0; c < 3; ++c) lt.dir[i].kd[c] = 65280;  // the largest 8.8 product: 522,240 in all
    EXPECT_TRUE(linear_diffuse_fits(lt));
    lt.dir[7].kd[2] += (1u << 19) - (1u << 10) - 8 * 65280u;  // exactly the limit on blue
    EXPECT_TRUE(linear_diffuse_fits(lt));
    lt.dir[7].kd[2] += 1;
    EXPECT_FALSE(linear_diffuse_fits(lt));
}

// lit_everywhere's margin through the real normalisation: vertex normals at N.L = linear_lit_margin
// exactly, some nearly opposite (their interpolation is short, where unit_of's rounding weighs most),
// and every normal interpolated between two of them, with the planes' error (+-0.1 raw units) added:
// the computed N.L of each (unit_of_i32, the kernels' normalisation), rounded to 1.15 as add_light
// rounds it, opens the specular gate (>= specular_ramp_d15).
TEST(LinearDiffuse, TheLitMarginHoldsForShortNormals) {
    std::mt19937 rng(shade_test::seed("LinearDiffuse.TheLitMarginHoldsForShortNormals"));
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int checked = 0;
    std::int32_t worst = INT32_MAX;  // the smallest computed N.L, 2^28 units
    for (int t = 0; t < 2000; ++t) {
        // L along a random direction; two vertex normals at the margin and with opposite tangents.
        double l[3] = {g(rng), g(rng), g(rng)};
        const double ll = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
        for (double& c : l) c /= ll;
        double a[3] = {g(rng), g(rng), g(rng)};  // a tangent: a - (a.l) l, normalised
        const double al = a[0] * l[0] + a[1] * l[1] + a[2] * l[2];
        for (int c = 0; c < 3; ++c) a[c] -= al * l[c];
        const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        const vec3_n lq = shade_test::n14(int(std::lround(l[0] * 16384)), int(std::lround(l[1] * 16384)),
                                          int(std::lround(l[2] * 16384)));
        const q3d::detail::unit_i32 lw = shade::detail::widen(lq);
        const double s = double(shade::linear_lit_margin) / double(1 << 28);  // N.L at the margin for |N| = 1
        const double cs = std::sqrt(1 - s * s);
        std::int32_t v[2][3];
        for (int j = 0; j < 2; ++j)
            for (int c = 0; c < 3; ++c)
                v[j][c] = static_cast<std::int32_t>(std::lround((s * l[c] + (j == 0 ? cs : -cs) * a[c] / la) * 16384));
        // Rounding may leave a vertex short of the margin: step it along L's largest component until
        // its N.L with the rounded L reaches the margin (each step adds at least 16384 / sqrt(3)).
        const std::int32_t lc[3] = {lw.x, lw.y, lw.z};
        int big = 0;
        for (int c = 1; c < 3; ++c) big = std::abs(lc[c]) > std::abs(lc[big]) ? c : big;
        for (auto& vj : v)
            while (lc[0] * vj[0] + lc[1] * vj[1] + lc[2] * vj[2] < shade::linear_lit_margin)
                vj[big] += lc[big] > 0 ? 1 : -1;
        lighting<1> lt;
        lt.dir_count = 1;
        lt.dir[0].l = lq;
        const std::int32_t tri[3][3] = {
            {v[0][0], v[0][1], v[0][2]}, {v[1][0], v[1][1], v[1][2]}, {v[0][0], v[0][1], v[0][2]}};
        ASSERT_TRUE(lit_everywhere(lt, tri));
        for (int k = 0; k <= 64; ++k) {
            const double w = k / 64.0;
            std::int32_t n[3];
            for (int c = 0; c < 3; ++c)
                n[c] = static_cast<std::int32_t>(std::lround(((1 - w) * v[0][c] + w * v[1][c] + 0.1 * u(rng)) * 65536));
            const q3d::detail::unit_i32 nn = shade::detail::unit_of_i32(n[0], n[1], n[2]);
            const std::int32_t d = shade::detail::dot_i32(nn, lw);
            worst = std::min(worst, d);
            ++checked;
            ASSERT_GE(std::uint32_t(d + 4096) >> 13, shade::specular_ramp_d15) << "trial " << t << " w " << w;
        }
    }
    std::printf("lit margin: %d short and long normals, smallest computed N.L %d (2^28 units)\n", checked, worst);
}

// lit_everywhere: every vertex normal at N.L >= linear_lit_margin (1/16 + 2^-10) for every light, else not.
TEST(LinearDiffuse, LitEverywhereNeedsTheMarginAtEveryVertex) {
    lighting<2> lt;
    lt.dir_count = 2;
    lt.dir[0].l = shade_test::n14(0, 0, 16384);
    lt.dir[1].l = shade_test::n14(16384, 0, 0);
    std::int32_t n[3][3] = {{1040, 0, 16384}, {1040, 0, 16384}, {1040, 0, 16384}};  // N.L1 = 2^24 + 2^18
    EXPECT_TRUE(lit_everywhere(lt, n));
    n[2][0] = 1039;  // one vertex just inside the margin for light 1
    EXPECT_FALSE(lit_everywhere(lt, n));
    n[2][0] = 16384;
    n[2][2] = -1;  // light 0 behind that vertex
    EXPECT_FALSE(lit_everywhere(lt, n));
}

// What the form costs in RAM: the adaptive kernel's second combined kernel (its two lighting copies
// and matrices), printed for docs/shading.md; a MaxLights 1 kernel has none.
TEST(LinearDiffuse, TheSecondKernelsSize) {
    using fb = framebuffer<rgb565>;
    using linear_kernel = combined_shader<fb, depth_buffer, F | feature_linear_diffuse, 4>;
    std::printf("second kernel: %zu bytes at MaxLights 4; adaptive_shader: %zu bytes at MaxLights 4, %zu at 1\n",
                sizeof(linear_kernel), sizeof(adaptive_shader<fb, depth_buffer, F, 4>),
                sizeof(adaptive_shader<fb, depth_buffer, F, 1>));
    EXPECT_GT(sizeof(adaptive_shader<fb, depth_buffer, F, 4>), sizeof(linear_kernel));
}
