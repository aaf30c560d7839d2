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

// Random triangles x spans of min_len .. min_len + len_range - 1 pixels x 3 budgets: the adaptive
// kernel (whatever path it takes: exact, one segment, 2^k segments) within budget + 1 LSB of phong.
struct sweep_result {
    int worst_excess = -99, long_segments = 0, single_segments = 0;
};

sweep_result sweep_against_phong(const char* name, int min_len, int len_range) {
    std::mt19937 rng(shade_test::seed(name));
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    sweep_result r;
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
            const int len = min_len + static_cast<int>(u(rng) * len_range);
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
                EXPECT_TRUE(hook(0, 1, 2, static_cast<const clip_vertex<6>*>(v)));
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
                r.worst_excess = std::max(r.worst_excess, err - allowed);
                r.long_segments += ad.k() >= 3;
                r.single_segments += len > 2 && ad.segment_length() >= std::uint32_t(len - 1);
                EXPECT_LE(err, allowed) << "n " << n << " trial " << trial << " budget " << budget << " k " << ad.k()
                                        << " length " << ad.segment_length() << " span " << len;
            }
        }
    }
    std::printf("%s: worst (error - allowed) = %d LSB; spans with k >= 3: %d; drawn as one segment: %d\n", name,
                r.worst_excess, r.long_segments, r.single_segments);
    return r;
}

} // namespace

TEST(ShadeAdaptive, PickedKKeepsTheBudget) {
    const sweep_result r = sweep_against_phong("PickedKKeepsTheBudget", 8, 200);
    EXPECT_GT(r.long_segments, 0);  // the bound is not so loose that it never allows long segments
}

// Short spans (3..24 pixels, as on dense meshes): the one-segment path (n - 1 <= L_max, L_max any
// integer) is taken and keeps the budget too.
TEST(ShadeAdaptive, ShortSpansAsOneSegmentKeepTheBudget) {
    const sweep_result r = sweep_against_phong("ShortSpansAsOneSegmentKeepTheBudget", 3, 22);
    EXPECT_GT(r.single_segments, 0);
}

// The longest fitting segment: every length up to it fits, the next does not (or it is 2^k_max).
TEST(ShadeAdaptive, ChooseLengthIsTheLargestFit) {
    for (std::uint32_t w : {0u, 30u, 300u, 3000u, 30000u})
        for (std::uint64_t w2 : {0ull, 500ull, 20000ull, 400000ull})
            for (std::uint64_t w1 : {0ull, 300ull})
                for (std::uint32_t budget : {0u, 64u, 256u, 2048u}) {
                    const std::uint32_t len = choose_length(w, w2, w1, budget, 8);
                    ASSERT_GE(len, 1u);
                    ASSERT_LE(len, 256u);
                    const std::uint32_t k = static_cast<std::uint32_t>(choose_k(w, w2, w1, budget, 8));
                    EXPECT_GE(len, 1u << k);
                    const bool curved = budget != 0 && w != 0 && (w2 != 0 || w1 != 0);
                    for (std::uint32_t l = 2; curved && l <= len; ++l) {
                        EXPECT_TRUE(segment_fits(l, w, w2, w1, budget));
                    }
                    if (curved && len < 256u) {
                        EXPECT_FALSE(segment_fits(len + 1, w, w2, w1, budget)) << w << " " << w2 << " " << budget;
                    }
                }
}

// A zero budget, and spans of 1 or 2 pixels at any budget: exactly phong, bit for bit.
TEST(ShadeAdaptive, ExactPathIsPhongBitForBit) {
    scene sc(32);
    std::mt19937 rng(shade_test::seed("ExactPathIsPhongBitForBit"));
    std::uniform_int_distribution<int> nd(-12000, 12000);
    for (int trial = 0; trial < 300; ++trial) {
        clip_vertex<6> v[3]{};
        for (int j = 0; j < 3; ++j) {
            v[j].v[0] = nd(rng) / 2;
            v[j].v[1] = nd(rng) / 2;
            v[j].v[2] = 14000;
            v[j].v[5] = -3 * 4096;
        }
        const int len = trial % 3 == 0 ? 40 : 1 + trial % 2;
        const std::uint32_t budget = trial % 3 == 0 ? 0u : 2048u;
        span<6> s{};
        s.x1 = len;
        for (int c = 0; c < 6; ++c) {
            s.v[c] = v[0].v[c] * 65536;
            s.dv[c] = (v[1].v[c] - v[0].v[c]) * 65536 / 64;
        }
        row_target ta(len), tp(len);
        adaptive_state st{};
        adaptive_triangle<F> hook{&st};
        ASSERT_TRUE(hook(0, 1, 2, static_cast<const clip_vertex<6>*>(v)));
        adaptive_shader<row_target, no_depth, F, 4> ad(ta, nullptr, sc.lt, sc.spec, st, budget, 8);
        ad(s);
        phong_shader<row_target, no_depth, F, 4> ph(tp, nullptr, sc.lt, sc.spec);
        ph(s);
        for (int x = 0; x < len; ++x) {
            const rgb888 a = ta.px[std::size_t(x)], b = tp.px[std::size_t(x)];
            ASSERT_TRUE(a.r == b.r && a.g == b.g && a.b == b.b) << "trial " << trial << " x " << x;
        }
    }
}
