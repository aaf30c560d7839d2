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
        if (shade::detail::dot_i32(n, shade::detail::widen(lt.dir[i].l)) <= 0) return false;
    return true;
}

// The worst |linear - per light| over the channels at n, 2^-16 LSB.
template <unsigned Fs, int M>
std::uint32_t deviation(const linear_lighting<M>& ll, const pixel_lighting<M>& pl, q3d::detail::unit_i32 n) {
    const rgb_intensity a = light_sum_linear<Fs>(ll, n), b = light_sum_px<Fs>(pl, n);
    auto d = [](std::uint32_t x, std::uint32_t y) { return x > y ? x - y : y - x; };
    return std::max({d(a.r, b.r), d(a.g, b.g), d(a.b, b.b)});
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
        const std::uint32_t bound = linear_diffuse_error_q8(sc.lt) * 256;
        for (int t = 0; t < 2000; ++t) {
            const q3d::detail::unit_i32 n = random_unit(rng);
            if (!all_lit(sc.lt, n)) continue;
            ++points;
            const std::uint32_t d = deviation<F>(ll, pl, n);
            ASSERT_LE(d, bound) << "scene " << scenes << " n " << n.x << " " << n.y << " " << n.z;
            worst_ratio = std::max(worst_ratio, double(d) / bound);
        }
    }
    std::printf("linear diffuse: %d scenes, %d lit normals, worst deviation / bound = %.3f\n", scenes, points,
                worst_ratio);
    EXPECT_GT(points, 10000);
}

// The extremes: eight white lights at full colour (the sum of kd at the fit limit), normals along
// each light (where the per-light form clamps d at 1.0) and grazing ones; the 3x3 form stays within
// its bound, with no overflow (UBSan in CI).
TEST(LinearDiffuse, EightFullLightsAtTheLimit) {
    light_set<8> ls;
    const double dirs[8][3] = {{0, 0, 1}, {1, 0, 1}, {-1, 0, 1}, {0, 1, 1},
                               {0, -1, 1}, {1, 1, 2}, {-1, -1, 2}, {1, -1, 3}};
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
    const std::uint32_t bound = linear_diffuse_error_q8(lt) * 256;
    std::uint32_t worst = 0;
    for (int i = 0; i < 8; ++i) {
        const q3d::detail::unit_i32 n = shade::detail::widen(lt.dir[i].l);
        if (all_lit(lt, n)) worst = std::max(worst, deviation<0u>(ll, pl, n));
    }
    std::mt19937 rng(shade_test::seed("LinearDiffuse.EightFullLightsAtTheLimit"));
    for (int t = 0; t < 200000; ++t) {
        const q3d::detail::unit_i32 n = random_unit(rng);
        if (all_lit(lt, n)) worst = std::max(worst, deviation<0u>(ll, pl, n));
    }
    std::printf("eight full lights: worst deviation %u of %u (2^-16 LSB)\n", worst, bound);
    EXPECT_LE(worst, bound);
    // One more light's worth of kd no longer fits 32 bits: the kernel is not used.
    lt.dir[0].kd[1] += (1u << 19) - lt.dir[0].kd[1];
    EXPECT_FALSE(linear_diffuse_fits(lt));
}

// lit_everywhere: every vertex normal at N.L >= 2^17 for every light, else not.
TEST(LinearDiffuse, LitEverywhereNeedsTheMarginAtEveryVertex) {
    lighting<2> lt;
    lt.dir_count = 2;
    lt.dir[0].l = shade_test::n14(0, 0, 16384);
    lt.dir[1].l = shade_test::n14(16384, 0, 0);
    std::int32_t n[3][3] = {{8, 0, 16384}, {8, 0, 16384}, {8, 0, 16384}};  // N.L1 = 2^17
    EXPECT_TRUE(lit_everywhere(lt, n));
    n[2][0] = 7;  // one vertex just inside the margin for light 1
    EXPECT_FALSE(lit_everywhere(lt, n));
    n[2][0] = 16384;
    n[2][2] = -1;  // light 0 behind that vertex
    EXPECT_FALSE(lit_everywhere(lt, n));
}
