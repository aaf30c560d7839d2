// The adaptive segment length: choose_k's arithmetic, and the bound it rests on, measured: on random
// triangles the k it picks keeps combined within budget + 1 LSB (the +1: both sides round to 8 bits)
// of exact per-pixel lighting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "shade_test_util.hpp"

using namespace q3d;
using namespace q3d::shade;
using shade_test::row_target;
using shade_test::v16;

TEST(ShadeAdaptive, ChooseKArithmetic) {
    EXPECT_EQ(choose_k(100, 1000, 0, 0, 6), 0);       // no budget
    EXPECT_EQ(choose_k(0, 1000, 1000, 256, 6), 6);    // flat: the longest segments
    EXPECT_EQ(choose_k(100, 0, 0, 256, 5), 5);        // nothing curved
    EXPECT_EQ(choose_k(1u << 16, 1, 0, 256, 6), 0);   // a radian per pixel
    EXPECT_EQ(choose_k(100, 1000, 0, 256, 0), 0);     // k_max 0
    int prev = 0;
    for (std::uint32_t b = 1; b < 100000; b = b * 2 + 1) {  // monotonic in the budget
        const int k = choose_k(500, 20000, 300, b, max_segment_k);
        EXPECT_GE(k, prev);
        prev = k;
    }
    EXPECT_EQ(prev, max_segment_k);
    // The quadratic bound itself: 4^k w^2 W2 / 8 <= budget exactly at the edge.
    // w = 2^-8 rad/px (256 in q16), W2 = 8 LSB (2048 in q8), budget 1 LSB: 4^k * 2^-16 * 8 / 8 <= 1 -> k = 8.
    EXPECT_EQ(choose_k(256, 2048, 0, 256, 8), 8);
    EXPECT_EQ(choose_k(512, 2048, 0, 256, 8), 7);
}

namespace {

constexpr unsigned F = feature_specular | feature_point_lights;

struct scene {
    light_set<4> ls;
    material mat;
    lighting<4> lt;
    std::vector<std::uint16_t> storage = std::vector<std::uint16_t>(specular_table::entries_for(12));
    specular_table spec;
    explicit scene(int n) {
        light d;
        d.vector = v16(-1, 1, 1);
        (void)ls.add(d);
        light p;
        p.kind = light_kind::point;
        p.vector = v16(1.5, 1, -1.6);
        (void)ls.add(p);
        mat.diffuse = {200, 130, 96};
        mat.specular = {170, 170, 170};
        mat.shininess = n;
        EXPECT_EQ(prepare(ls, mat, 12, lt), status::ok);
        EXPECT_EQ(prepare_specular(spec, storage.data(), storage.size(), 12, n), status::ok);
    }
};

} // namespace

TEST(ShadeAdaptive, PickedKKeepsTheBudget) {
    std::mt19937 rng(shade_test::seed("PickedKKeepsTheBudget"));
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int worst_excess = -99, long_segments = 0;
    for (int n : {8, 32, 128}) {
        scene sc(n);
        for (int trial = 0; trial < 400; ++trial) {
            // A random triangle: a base normal towards the viewer, vertex normals spread by up to ~0.6 rad.
            const double spread = 0.6 * u(rng);
            double base[3] = {g(rng) * 0.5, g(rng) * 0.5, 1.0};
            clip_vertex<6> v[3]{};
            for (int j = 0; j < 3; ++j) {
                double d[3] = {base[0] + g(rng) * spread, base[1] + g(rng) * spread, base[2] + g(rng) * spread};
                const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                for (int c = 0; c < 3; ++c) v[j].v[c] = static_cast<std::int32_t>(std::lround(d[c] / l * 16384));
                const double p[3] = {g(rng) * 0.3, g(rng) * 0.3, -3.0 + g(rng) * 0.3};
                for (int c = 0; c < 3; ++c) v[j].v[3 + c] = static_cast<std::int32_t>(std::lround(p[c] * 4096));
            }
            // A span from a point on edge 0-2 to one on edge 1-2, as the rasterizer would give.
            const double ta = u(rng), tb = u(rng);
            const int len = 8 + static_cast<int>(u(rng) * 200);
            span<6> s{};
            s.x1 = len;
            for (int c = 0; c < 6; ++c) {
                const double a = v[0].v[c] + (v[2].v[c] - v[0].v[c]) * ta, b = v[1].v[c] + (v[2].v[c] - v[1].v[c]) * tb;
                s.v[c] = static_cast<std::int32_t>(std::lround(a * 65536));
                s.dv[c] = static_cast<std::int32_t>(std::lround((b - a) * 65536 / (len - 1)));
            }
            for (std::uint32_t budget : {128u, 256u, 1024u}) {
                row_target ta_(len), tp(len);
                adaptive_state st{};
                adaptive_triangle<F> hook{&st};
                ASSERT_TRUE(hook(0, 1, 2, static_cast<const clip_vertex<6>*>(v)));
                adaptive_shader<row_target, no_depth, F, 4> ad(ta_, nullptr, sc.lt, sc.spec, st, budget, 8);
                ad(s);
                phong_shader<row_target, no_depth, F, 4> ph(tp, nullptr, sc.lt, sc.spec);
                ph(s);
                int err = 0;
                for (int x = 0; x < len; ++x) {
                    const rgb888 a = ta_.px[std::size_t(x)], b = tp.px[std::size_t(x)];
                    err = std::max({err, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
                }
                const int allowed = static_cast<int>(budget / 256) + 1;
                worst_excess = std::max(worst_excess, err - allowed);
                long_segments += ad.k() >= 3;
                EXPECT_LE(err, allowed) << "n " << n << " trial " << trial << " budget " << budget << " k " << ad.k();
            }
        }
    }
    std::printf("worst (error - allowed) = %d LSB; spans with k >= 3: %d\n", worst_excess, long_segments);
    EXPECT_GT(long_segments, 0);  // the bound is not so loose that it never allows long segments
}
