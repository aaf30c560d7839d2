// The adaptive segment length: choose_k's arithmetic, and the bound it rests on, measured: on random
// triangles the k it picks keeps combined within budget + 1 LSB (the +1: both sides round to 8 bits)
// of exact per-pixel lighting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "q3d/shade/adaptive_whole.hpp"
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

// The hooks the pipeline and the rasterizer call before a triangle's spans, with its vertices.
template <class Shader>
void begin(Shader& ad, const clip_vertex<6>* v) {
    ad.set_segment_min_interior(0);  // these spans carry no screen positions: the bound on every one
    ad.set_freeze_min_pixels(0);     // and every triangle tried for one L and H (adaptive_freeze.hpp)
    ad.set_whole_min_pixels(0);      // and for level (a)
    EXPECT_TRUE(ad.triangle_hook()(0, 1, 2, v));
    screen_vertex<6> sv[3]{};
    for (int j = 0; j < 3; ++j)
        for (int c = 0; c < 6; ++c) sv[j].v[c] = v[j].v[c];
    ad.begin_triangle(sv[0], sv[1], sv[2]);
}

// A random triangle (vertex normals spread around a base normal towards the viewer, positions
// around z = -3 in varying units) and a span from a point on edge 0-2 to one on edge 1-2, as the
// rasterizer would give, of min_len .. min_len + len_range - 1 pixels.
struct random_span {
    clip_vertex<6> v[3]{};
    span<6> s{};
    int len = 0;
    double ta = 0, tb = 0;  // where the span starts and ends on edges 0-2 and 1-2
};

// The span's varyings c from the vertices' (as make_random_span sets them).
void span_varying(random_span& r, int c) {
    const double a = r.v[0].v[c] + (r.v[2].v[c] - r.v[0].v[c]) * r.ta;
    const double b = r.v[1].v[c] + (r.v[2].v[c] - r.v[1].v[c]) * r.tb;
    r.s.v[c] = static_cast<std::int32_t>(std::lround(a * 65536));
    r.s.dv[c] = static_cast<std::int32_t>(std::lround((b - a) * 65536 / (r.len - 1)));
}

template <class Rng>
random_span make_random_span(Rng& rng, double spread, double tilt, double size, int min_len, int len_range) {
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    random_span r;
    const double base[3] = {g(rng) * tilt, g(rng) * tilt, 1.0};
    for (int j = 0; j < 3; ++j) {
        const double d[3] = {base[0] + g(rng) * spread, base[1] + g(rng) * spread, base[2] + g(rng) * spread};
        const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int c = 0; c < 3; ++c) r.v[j].v[c] = static_cast<std::int32_t>(std::lround(d[c] / l * 16384));
        const double p[3] = {g(rng) * size, g(rng) * size, -3.0 + g(rng) * size};
        for (int c = 0; c < 3; ++c) r.v[j].v[3 + c] = static_cast<std::int32_t>(std::lround(p[c] * 4096));
    }
    r.ta = u(rng);
    r.tb = u(rng);
    r.len = min_len + static_cast<int>(u(rng) * len_range);
    r.s.x1 = r.len;
    for (int c = 0; c < 6; ++c) span_varying(r, c);
    return r;
}

// The span drawn by adaptive (hook + shader) and by phong: the worst channel error minus what the
// budget allows (budget + 1 LSB: both sides round to 8 bits), and the path adaptive took.
struct span_check {
    int excess = 0;
    int k = 0;
    std::uint32_t length = 1;
    bool frozen = false;  // lit with one L and H (point lights, a local viewer)
    bool linear = false;  // the diffuse sum as one 3x3 product (linear_diffuse.hpp)
};

template <unsigned Features>
span_check check_span(const random_span& r, const lighting<4>& lt, const specular_table& spec, std::uint32_t budget) {
    row_target ta(r.len), tp(r.len);
    adaptive_shader<row_target, no_depth, Features, 4> ad(ta, nullptr, lt, spec, budget, 8);
    begin(ad, r.v);
    ad(r.s);
    phong_shader<row_target, no_depth, Features, 4> ph(tp, nullptr, lt, spec);
    ph(r.s);
    int err = 0;
    for (int x = 0; x < r.len; ++x) {
        const rgb888 a = ta.px[std::size_t(x)], b = tp.px[std::size_t(x)];
        err = std::max({err, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
    }
    return {err - (static_cast<int>(budget / 256) + 1), ad.k(), ad.segment_length(), ad.frozen_triangle(),
            ad.linear_triangle()};
}

// Random triangles x spans x 3 budgets: the adaptive kernel (whatever path it takes: exact, one
// segment, 2^k segments) within budget + 1 LSB of phong.
struct sweep_result {
    int worst_excess = -99, long_segments = 0, single_segments = 0;
};

sweep_result sweep_against_phong(const char* name, int min_len, int len_range) {
    std::mt19937 rng(shade_test::seed(name));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    sweep_result r;
    for (int n : {8, 32, 128}) {
        scene sc(n);
        for (int trial = 0; trial < 400; ++trial) {
            // One trial in four nearly flat and small (normals within ~0.003, corners within ~0.03
            // units: the point light turns little along a span): spans that fit one segment, so
            // every seed takes that path, not only a lucky one.
            const bool flat = trial % 4 == 0;
            const random_span rs = make_random_span(rng, (flat ? 0.005 : 0.6) * u(rng), 0.5, flat ? 0.03 : 0.3,
                                                    min_len, len_range);
            for (std::uint32_t budget : {128u, 256u, 1024u}) {
                const span_check c = check_span<F>(rs, sc.lt, sc.spec, budget);
                r.worst_excess = std::max(r.worst_excess, c.excess);
                r.long_segments += c.k >= 3;
                r.single_segments += rs.len > 2 && c.length >= std::uint32_t(rs.len - 1);
                EXPECT_LE(c.excess, 0) << "n " << n << " trial " << trial << " budget " << budget << " k " << c.k
                                       << " length " << c.length << " span " << rs.len;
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
        adaptive_shader<row_target, no_depth, F, 4> ad(ta, nullptr, sc.lt, sc.spec, budget, 8);
        begin(ad, v);
        ad(s);
        phong_shader<row_target, no_depth, F, 4> ph(tp, nullptr, sc.lt, sc.spec);
        ph(s);
        for (int x = 0; x < len; ++x) {
            const rgb888 a = ta.px[std::size_t(x)], b = tp.px[std::size_t(x)];
            ASSERT_TRUE(a.r == b.r && a.g == b.g && a.b == b.b) << "trial " << trial << " x " << x;
        }
    }
}

// The bound holds wherever the formula goes: shininess 1..1024, lights from any side (the terminator
// and the specular gate inside the triangle), point lights near and far, a local viewer, saturated
// channels (bright lights and materials: the min(255, .) kink), several lights, coarse t^n tables.
// Each trial draws a random scene and a random triangle; adaptive within budget + 1 LSB of phong.
using shade_test::make_random_scene;
using shade_test::random_scene;

TEST(ShadeAdaptive, BoundHoldsForAnyShininessLightAndSaturation) {
    std::mt19937 rng(shade_test::seed("BoundHoldsForAnyShininessLightAndSaturation"));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int worst = -99, trials = 0, interpolated = 0, frozen = 0, frozen_segments = 0;
    for (int n : {1, 2, 3, 5, 8, 16, 32, 64, 128, 256, 512, 1024}) {
        for (int scene_i = 0; scene_i < 40; ++scene_i) {
            const bool local = scene_i % 4 == 3;
            random_scene sc;
            make_random_scene(rng, n, local, sc);
            for (int t = 0; t < 8; ++t) {
                const random_span rs = make_random_span(rng, 0.5 * u(rng) * u(rng), 0.6, 0.02 + 0.3 * u(rng),
                                                        t % 2 == 0 ? 3 : 8, t % 2 == 0 ? 22 : 200);
                for (std::uint32_t budget : {128u, 256u, 1024u, 4096u}) {
                    const span_check r = local ? check_span<all_features>(rs, sc.lt, sc.spec, budget)
                                               : check_span<feature_specular | feature_point_lights>(rs, sc.lt, sc.spec,
                                                                                                     budget);
                    worst = std::max(worst, r.excess);
                    ++trials;
                    interpolated += r.length >= 2;
                    frozen += r.frozen;
                    frozen_segments += r.frozen && r.length >= 2;
                    EXPECT_LE(r.excess, 0) << "n " << n << " scene " << scene_i << " trial " << t << " budget " << budget
                                           << " frozen " << r.frozen << " length " << r.length;
                }
            }
        }
    }
    std::printf("random scenes: %d spans (%d interpolated; %d frozen, %d of them interpolated), worst (error - "
                "allowed) = %d LSB\n",
                trials, interpolated, frozen, frozen_segments, worst);
    EXPECT_GT(interpolated, trials / 10);  // the bound is not so loose that the test only sees exact spans
    EXPECT_GT(frozen, trials / 20);        // nor the freeze's error so loose that no triangle is frozen
    EXPECT_GT(frozen_segments, 0);
}

// Two or three directional lights (viewer at infinity), any shininess and colours: triangles that
// every light lights all over take the 3x3 diffuse form (linear_diffuse.hpp) at levels (b) and (c),
// with its error taken from the budget. Adaptive within budget + 1 LSB of phong; one-sided and
// two-sided (every normal flipped where the triangle faces away).
// Directional lights: varyings 3..5 are the exact vertex lighting (as adaptive_vertex gives it), not
// positions.
template <unsigned Fs>
void with_vertex_lighting(random_span& r, const random_scene& sc) {
    for (int j = 0; j < 3; ++j) {
        const vec3_n n = shade_test::n14(r.v[j].v[0], r.v[j].v[1], r.v[j].v[2]);
        const std::int32_t p[3] = {0, 0, 0};
        const rgb_intensity I = light_at<Fs>(sc.lt, sc.spec, n, p);
        r.v[j].v[3] = static_cast<std::int32_t>((I.r + 256u) >> 9);
        r.v[j].v[4] = static_cast<std::int32_t>((I.g + 256u) >> 9);
        r.v[j].v[5] = static_cast<std::int32_t>((I.b + 256u) >> 9);
    }
    for (int c = 3; c < 6; ++c) span_varying(r, c);
}

template <unsigned Fs>
void linear_sweep(const char* name) {
    std::mt19937 rng(shade_test::seed(name));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int worst = -99, trials = 0, linear = 0, linear_segments = 0;
    for (int n : {1, 4, 16, 32, 128, 1024}) {
        for (int scene_i = 0; scene_i < 60; ++scene_i) {
            random_scene sc;
            make_random_scene(rng, n, false, sc, false);
            if (sc.lt.dir_count < 2) continue;
            for (int t = 0; t < 8; ++t) {
                random_span rs = make_random_span(rng, 0.5 * u(rng) * u(rng), 0.6, 0.02 + 0.3 * u(rng),
                                                  t % 2 == 0 ? 3 : 8, t % 2 == 0 ? 22 : 200);
                if ((Fs & feature_two_sided) != 0 && scene_i % 2 == 1) {  // seen from its back: every normal away
                    for (auto& v : rs.v)
                        for (int c = 0; c < 3; ++c) v.v[c] = -v.v[c];
                    for (int c = 0; c < 3; ++c) span_varying(rs, c);
                }
                with_vertex_lighting<Fs>(rs, sc);
                for (std::uint32_t budget : {128u, 256u, 1024u, 4096u}) {
                    const span_check r = check_span<Fs>(rs, sc.lt, sc.spec, budget);
                    worst = std::max(worst, r.excess);
                    ++trials;
                    linear += r.linear;
                    linear_segments += r.linear && r.length >= 2;
                    EXPECT_LE(r.excess, 0) << "n " << n << " scene " << scene_i << " trial " << t << " budget " << budget
                                           << " linear " << r.linear << " length " << r.length;
                }
            }
        }
    }
    std::printf("%s: %d spans (%d linear, %d of them interpolated), worst (error - allowed) = %d LSB\n", name, trials,
                linear, linear_segments, worst);
    EXPECT_GT(linear, trials / 10);  // the lit test is not so strict that the form is never used
    EXPECT_GT(linear_segments, 0);
}

TEST(ShadeAdaptive, LinearDiffuseKeepsTheBudget) { linear_sweep<feature_specular>("LinearDiffuseKeepsTheBudget"); }
TEST(ShadeAdaptive, LinearDiffuseKeepsTheBudgetTwoSided) {
    linear_sweep<feature_specular | feature_two_sided>("LinearDiffuseKeepsTheBudgetTwoSided");
}

// Level (a), the whole triangle interpolated from the exact vertex lighting: random triangles
// rasterized into a 64x64 frame (directional lights from anywhere, a viewer at infinity, shininess
// 1..1024, saturating colours): every pixel within budget + 1 LSB of phong.
namespace {

constexpr unsigned Fd = feature_specular;

struct frame64 {
    std::vector<rgb888> px = std::vector<rgb888>(64 * 64, rgb888{0, 0, 0});
    framebuffer<rgb888> fb{px.data(), 64, 64};
};

template <unsigned F = Fd, class Rng>
void random_screen_triangle(Rng& rng, const random_scene& sc, screen_vertex<6> v[3], double base_z = 1.0) {
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double spread = 0.4 * u(rng) * u(rng);
    const double base[3] = {g(rng) * 0.6, g(rng) * 0.6, base_z};
    for (int j = 0; j < 3; ++j) {
        const double d[3] = {base[0] + g(rng) * spread, base[1] + g(rng) * spread, base[2] + g(rng) * spread};
        const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int c = 0; c < 3; ++c) v[j].v[c] = static_cast<std::int32_t>(std::lround(d[c] / l * 16384));
        v[j].x = static_cast<std::int32_t>(u(rng) * 64 * 16);
        v[j].y = static_cast<std::int32_t>(u(rng) * 64 * 16);
        v[j].z = 100;
        // The vertex lighting as adaptive_vertex computes it (8.7, rounded).
        const vec3_n n = shade_test::n14(v[j].v[0], v[j].v[1], v[j].v[2]);
        const std::int32_t p[3] = {0, 0, 0};
        const rgb_intensity I = light_at<F>(sc.lt, sc.spec, n, p);
        v[j].v[3] = static_cast<std::int32_t>((I.r + 256u) >> 9);
        v[j].v[4] = static_cast<std::int32_t>((I.g + 256u) >> 9);
        v[j].v[5] = static_cast<std::int32_t>((I.b + 256u) >> 9);
    }
}

// The triangle v drawn by the adaptive shader at `budget` (LSB << 8) and by phong into 64x64 frames:
// the largest channel difference; `whole` says whether adaptive drew it whole (level (a)).
template <unsigned F = Fd>
int adaptive_vs_phong(const random_scene& sc, const screen_vertex<6> v[3], const raster_config& rc,
                      std::uint32_t budget, bool& whole) {
    frame64 fa, fp;
    adaptive_shader<framebuffer<rgb888>, no_depth, F, 4> ad(fa.fb, nullptr, sc.lt, sc.spec, budget, 8);
    ad.set_whole_min_pixels(0);  // the bound of level (a) on triangles of every size
    clip_vertex<6> cv[3]{};
    for (int j = 0; j < 3; ++j)
        for (int c = 0; c < 6; ++c) cv[j].v[c] = v[j].v[c];
    EXPECT_TRUE(ad.triangle_hook()(0, 1, 2, static_cast<const clip_vertex<6>*>(cv)));
    EXPECT_EQ(rasterize_triangle(v[0], v[1], v[2], rc, ad), status::ok);
    phong_shader<framebuffer<rgb888>, no_depth, F, 4> ph(fp.fb, nullptr, sc.lt, sc.spec);
    EXPECT_EQ(rasterize_triangle(v[0], v[1], v[2], rc, ph), status::ok);
    int err = 0;
    for (std::size_t i = 0; i < fa.px.size(); ++i) {
        const rgb888 a = fa.px[i], b = fp.px[i];
        err = std::max({err, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
    }
    whole = ad.whole_triangle();
    return err;
}

} // namespace

namespace {
// The worst (error - allowed) over checked triangles, how many, and how many were drawn whole.
struct budget_tally {
    int worst = -99, triangles = 0, whole = 0;
};
// The triangle v drawn by adaptive at each budget against phong: error <= budget + 1 LSB. where:
// shininess, scene and trial, for the failure message.
struct trial_id {
    int n, scene, trial;
};
template <unsigned F>
void check_budgets(const random_scene& sc, const screen_vertex<6> v[3], const raster_config& rc,
                   std::initializer_list<std::uint32_t> budgets, budget_tally& tally, trial_id where) {
    for (std::uint32_t budget : budgets) {
        bool drawn_whole = false;
        const int err = adaptive_vs_phong<F>(sc, v, rc, budget, drawn_whole);
        const int excess = err - (static_cast<int>(budget / 256) + 1);
        tally.worst = std::max(tally.worst, excess);
        ++tally.triangles;
        tally.whole += drawn_whole;
        EXPECT_LE(excess, 0) << "n " << where.n << " scene " << where.scene << " trial " << where.trial << " budget "
                             << budget << " whole " << drawn_whole;
    }
}
} // namespace

TEST(ShadeAdaptive, WholeTriangleKeepsTheBudget) {
    std::mt19937 rng(shade_test::seed("WholeTriangleKeepsTheBudget"));
    budget_tally tally;
    raster_config rc;
    rc.clip = {0, 0, 64, 64};
    rc.cull = cull_mode::none;
    for (int n : {1, 2, 4, 8, 32, 128, 512, 1024}) {
        for (int scene_i = 0; scene_i < 30; ++scene_i) {
            random_scene sc;
            make_random_scene(rng, n, false, sc, false);
            for (int t = 0; t < 10; ++t) {
                screen_vertex<6> v[3]{};
                random_screen_triangle(rng, sc, v);
                check_budgets<Fd>(sc, v, rc, {128u, 256u, 1024u, 4096u}, tally, {n, scene_i, t});
            }
        }
    }
    std::printf("whole triangles: %d of %d triangles interpolated whole, worst (error - allowed) = %d LSB\n", tally.whole,
                tally.triangles, tally.worst);
    EXPECT_GT(tally.whole, tally.triangles / 10);
}

namespace {
// Level (a)'s bound as the shader decides it: the least of whole_triangle_error and the quick tests'
// (adaptive_whole.hpp: the curvature form from above, the split bound), 8.8 LSB.
std::uint64_t level_a_bound(const random_scene& sc, const eval_noise& e, const std::int32_t* const nv[3]) {
    whole_tests<4> wt;
    wt.prepare(sc.lt, true, e, 0);
    whole_geometry<4> g;
    const std::uint64_t full = whole_triangle_error(sc.lt, true, e, nv);
    if (!measure_whole(sc.lt, nv, g)) return full;
    const std::uint64_t quick = wt.level_error(sc.lt, g);
    return quick < full ? quick : full;
}
} // namespace

// The split bound (adaptive_split.hpp) against what it bounds: random triangles drawn whole (level
// (a), forced by an unlimited budget) against phong; wherever the split bound is the least bound
// (it decides), the observed error, less its 1 LSB of rounding, stays within it.
TEST(ShadeAdaptive, SplitBoundHolds) {
    std::mt19937 rng(shade_test::seed("SplitBoundHolds"));
    raster_config rc;
    rc.clip = {0, 0, 64, 64};
    rc.cull = cull_mode::none;
    int tested = 0, worst = -99, empty = 0;
    for (int n : {2, 3, 4, 8, 16, 32, 64, 128, 256, 512, 1024}) {
        for (int scene_i = 0; scene_i < 30; ++scene_i) {
            random_scene sc;
            make_random_scene(rng, n, false, sc, false);
            const eval_noise e{3, 3, table_error15(n, sc.spec.bits())};
            for (int t = 0; t < 20; ++t) {
                screen_vertex<6> v[3]{};
                random_screen_triangle(rng, sc, v);
                const std::int32_t* nv[3] = {v[0].v, v[1].v, v[2].v};
                const std::uint64_t bound = level_a_bound(sc, e, nv);
                if (bound == UINT64_MAX || bound >= whole_triangle_error(sc.lt, true, e, nv)) continue;
                bool drawn_whole = false;
                const int err = adaptive_vs_phong(sc, v, rc, 0xFFFFFFFFu, drawn_whole);
                if (!drawn_whole) {  // no pixel centre inside: the rasterizer never began it
                    ++empty;
                    continue;
                }
                const int excess = err - 1 - static_cast<int>((bound + 255) / 256);
                worst = std::max(worst, excess);
                ++tested;
                EXPECT_LE(excess, 0) << "n " << n << " scene " << scene_i << " trial " << t << " bound " << bound;
            }
        }
    }
    std::printf("split bound: %d triangles where it is the least bound, worst (error - 1 - bound) = %d LSB (%d "
                "covered no pixel)\n", tested, worst, empty);
    EXPECT_GT(tested, 200);
    EXPECT_LT(empty, tested);
}

// Two-sided lighting (a normal pointing away from the viewer is lit as its negation): random
// triangles facing the viewer, facing away and edge-on (the flip inside the triangle), drawn whole,
// in segments or exact, every pixel within budget + 1 LSB of phong.
TEST(ShadeAdaptive, TwoSidedKeepsTheBudget) {
    constexpr unsigned F2 = Fd | feature_two_sided;
    std::mt19937 rng(shade_test::seed("TwoSidedKeepsTheBudget"));
    budget_tally tally;
    raster_config rc;
    rc.clip = {0, 0, 64, 64};
    rc.cull = cull_mode::none;
    for (int n : {2, 8, 32, 128}) {
        for (int scene_i = 0; scene_i < 20; ++scene_i) {
            random_scene sc;
            make_random_scene(rng, n, false, sc, false);
            sc.ls.two_sided = true;
            ASSERT_EQ(prepare(sc.ls, sc.mat, 12, sc.lt), status::ok);
            for (int t = 0; t < 12; ++t) {
                screen_vertex<6> v[3]{};
                random_screen_triangle<F2>(rng, sc, v, t % 3 == 0 ? 1.0 : (t % 3 == 1 ? -1.0 : 0.05));
                check_budgets<F2>(sc, v, rc, {256u, 1024u, 4096u}, tally, {n, scene_i, t});
            }
        }
    }
    std::printf("two-sided: %d of %d triangles interpolated whole, worst (error - allowed) = %d LSB\n", tally.whole,
                tally.triangles, tally.worst);
    EXPECT_GT(tally.whole, tally.triangles / 10);
}

// The slack of the level (a) bound: per random triangle (as above, 1 LSB budget scenes), the
// predicted error (whole_triangle_error) against the observed maximum error of the whole-triangle
// interpolation (forced: an unlimited budget) vs phong; a histogram of predicted / observed.
TEST(ShadeAdaptive, WholeTriangleBoundSlack) {
    std::mt19937 rng(shade_test::seed("WholeTriangleBoundSlack"));
    raster_config rc;
    rc.clip = {0, 0, 64, 64};
    rc.cull = cull_mode::none;
    int hist[6] = {0, 0, 0, 0, 0, 0};  // ratio < 1 (never), [1,2), [2,4), [4,8), [8,16), >= 16
    for (int n : {1, 8, 32, 128}) {
        for (int scene_i = 0; scene_i < 20; ++scene_i) {
            random_scene sc;
            make_random_scene(rng, n, false, sc, false);
            for (int t = 0; t < 10; ++t) {
                screen_vertex<6> v[3]{};
                random_screen_triangle(rng, sc, v);
                const std::int32_t* nv[3] = {v[0].v, v[1].v, v[2].v};
                const eval_noise e{3, 3, table_error15(n, sc.spec.bits())};
                const std::uint64_t predicted = level_a_bound(sc, e, nv);
                if (predicted == UINT64_MAX) continue;
                bool drawn_whole = false;
                const int err = adaptive_vs_phong(sc, v, rc, 0xFFFFFFFFu, drawn_whole);
                if (err < 2) continue;  // within rounding: no ratio
                // observed (8-bit) includes up to 1 LSB of rounding: compare the bound with err - 1.
                const double ratio = double(predicted) / 256.0 / double(err - 1);
                EXPECT_GE(ratio, 1.0) << "n " << n << " scene " << scene_i << " trial " << t;
                hist[ratio < 1 ? 0 : ratio < 2 ? 1 : ratio < 4 ? 2 : ratio < 8 ? 3 : ratio < 16 ? 4 : 5]++;
            }
        }
    }
    std::printf("level (a) predicted / observed: <1: %d, 1-2: %d, 2-4: %d, 4-8: %d, 8-16: %d, >=16: %d\n", hist[0],
                hist[1], hist[2], hist[3], hist[4], hist[5]);
}

// The bounds' 32-bit shortcuts (adaptive.hpp) against the 64-bit expressions they replace: every
// 16-bit first operand against boundary second operands, the limits of each shortcut, and a seeded
// random sweep of full-range operands (where the 64-bit fallback runs).
TEST(ShadeAdaptive, BoundShortcutsMatch64Bit) {
    using namespace q3d::shade::detail;
    const std::uint64_t bs[] = {1, 2, 3, 7, 16386, 65535, 65536, 0xFFFFFFFFu, 0x100000000ull, 0xFFFFFFFFFFFFull};
    const std::uint32_t cs[] = {0, 1, 0x7FFF, 0x8000, 0x12345, (1u << 27) + 5, (1u << 29) - 1, 1u << 29, 0xFFFFFFFFu};
    for (std::uint32_t a = 0; a <= 0xFFFFu; ++a) {
        for (std::uint64_t b : bs) {
            ASSERT_EQ(div_u64(a, b), a / b);
            ASSERT_EQ(div_s64(-std::int64_t(a), std::int64_t(b)), -std::int64_t(a) / std::int64_t(b));
            ASSERT_EQ(div_s64(std::int64_t(a) << 20, std::int64_t(b)), (std::int64_t(a) << 20) / std::int64_t(b));
        }
        for (std::uint32_t c : cs) ASSERT_EQ(mul_shr15(a, c), (std::uint64_t(a) * c) >> 15) << a << " " << c;
        ASSERT_EQ(diffuse_curvature(a), (std::uint64_t(a) * 37) / 32);
    }
    for (std::uint32_t a : {0x1FFFFu, 0x20000u, 0xFFFFFFFFu}) {
        ASSERT_EQ(diffuse_curvature(a), (std::uint64_t(a) * 37) / 32);
        for (std::uint32_t c : cs) ASSERT_EQ(mul_shr15(a, c), (std::uint64_t(a) * c) >> 15);
    }
    EXPECT_EQ(div_s64(INT64_MIN, 3), INT64_MIN / 3);
    EXPECT_EQ(div_s64(INT64_MAX, 1), INT64_MAX);
    std::mt19937_64 rng(shade_test::seed("BoundShortcutsMatch64Bit"));
    for (int i = 0; i < 200000; ++i) {
        const int sa = int(rng() % 64), sb = int(rng() % 63);
        const std::uint64_t a = rng() >> sa, b = (rng() >> sb) | 1u;
        ASSERT_EQ(div_u64(a, b), a / b);
        const std::int64_t s = std::int64_t(a >> 1) * ((rng() & 1) ? -1 : 1);
        ASSERT_EQ(div_s64(s, std::int64_t(b >> 1) + 1), s / (std::int64_t(b >> 1) + 1));
        const std::uint32_t x = std::uint32_t(rng() >> (32 + rng() % 32)), y = std::uint32_t(rng() >> (32 + rng() % 32));
        ASSERT_EQ(mul_shr15(x, y), (std::uint64_t(x) * y) >> 15);
    }
}

namespace {
// One light towards the viewer, a dull highlight (n = 8), and a right triangle with legs of about
// `size` pixels at (4, 4) whose vertex normals turn slowly: the scene of the size shortcuts below.
void dull_scene(random_scene& sc) {
    light l;
    l.color = {200, 200, 200};
    l.vector = v16(0.3, 0.4, 1.0);
    ASSERT_TRUE(sc.ls.add(l));
    sc.mat.ambient = {20, 20, 20};
    sc.mat.diffuse = {150, 120, 100};
    sc.mat.specular = {40, 40, 40};
    sc.mat.shininess = 8;
    ASSERT_EQ(prepare(sc.ls, sc.mat, 12, sc.lt), status::ok);
    sc.storage.assign(specular_table::entries_for(recommended_specular_bits(8)), 0);
    ASSERT_EQ(prepare_specular(sc.spec, sc.storage.data(), sc.storage.size(), recommended_specular_bits(8), 8), status::ok);
}
void dull_triangle(int size, int turn, screen_vertex<6> v[3]) {
    const int xy[3][2] = {{4, 4}, {4 + size, 6}, {6, 4 + size}};
    for (int j = 0; j < 3; ++j) {
        v[j].x = xy[j][0] * 16;
        v[j].y = xy[j][1] * 16;
        v[j].z = 100;
        v[j].v[0] = 3 * turn * j;
        v[j].v[1] = -2 * turn * j;
        v[j].v[2] = 16380 - 3 * j;
    }
}
raster_config clip64() {
    raster_config rc;
    rc.clip = {0, 0, 64, 64};
    rc.cull = cull_mode::none;
    return rc;
}
bool same_pixels(const frame64& a, const frame64& b) {
    return std::equal(a.px.begin(), a.px.end(), b.px.begin(),
                      [](rgb888 p, rgb888 q) { return p.r == q.r && p.g == q.g && p.b == q.b; });
}
} // namespace

// The size shortcut (adaptive_shader::too_small_for_segments): a triangle with few pixels inside its
// spans' ends goes exact without the segment bound, bit for bit phong's pixels; a large one still
// gets segments. Level (a) is kept out by not recording the mesh triangle (the pipeline hook).
TEST(ShadeAdaptive, SmallTrianglesSkipTheSegmentBound) {
    random_scene sc;
    dull_scene(sc);
    const raster_config rc = clip64();
    auto triangle = [](int size, screen_vertex<6> v[3]) { dull_triangle(size, 100, v); };
    for (int size : {5, 40}) {
        screen_vertex<6> v[3]{};
        triangle(size, v);
        frame64 fa, fp;
        adaptive_shader<framebuffer<rgb888>, no_depth, Fd, 4> ad(fa.fb, nullptr, sc.lt, sc.spec, 1024, 8);
        ASSERT_EQ(rasterize_triangle(v[0], v[1], v[2], rc, ad), status::ok);
        phong_shader<framebuffer<rgb888>, no_depth, Fd, 4> ph(fp.fb, nullptr, sc.lt, sc.spec);
        ASSERT_EQ(rasterize_triangle(v[0], v[1], v[2], rc, ph), status::ok);
        EXPECT_FALSE(ad.whole_triangle());
        if (size == 5) {
            EXPECT_EQ(ad.segment_length(), 1u);
            EXPECT_TRUE(same_pixels(fa, fp));
        } else {
            EXPECT_GT(ad.segment_length(), 1u);  // the bound ran and allows segments
        }
    }
}

// The whole-level shortcut (adaptive_shader::whole_min_pixels, default_whole_min_pixels): a mesh
// triangle of fewer pixels goes exact without level (a)'s decision, bit for bit phong's pixels, where
// with the shortcut off it is drawn whole; a larger one is still drawn whole. Drawn whole, the pixels
// are gouraud_shader's of the vertex lighting (v[3..5], the rasterizer's window from first_varying 3).
TEST(ShadeAdaptive, SmallTrianglesSkipTheWholeDecision) {
    static_assert(default_whole_min_pixels > 0);
    random_scene sc;
    dull_scene(sc);
    const raster_config rc = clip64();
    for (int size : {4, 30})
        for (int threshold : {default_whole_min_pixels, 0}) {
            screen_vertex<6> v[3]{};
            dull_triangle(size, 10, v);
            screen_vertex<3> lit[3]{};  // the vertex lighting alone, 8.7 (any values: level (a) only interpolates them)
            for (int j = 0; j < 3; ++j) {
                for (int c = 0; c < 3; ++c) v[j].v[3 + c] = 9000 + 4000 * j - 2500 * c;
                lit[j].x = v[j].x;
                lit[j].y = v[j].y;
                lit[j].z = v[j].z;
                for (int c = 0; c < 3; ++c) lit[j].v[c] = v[j].v[3 + c];
            }
            clip_vertex<6> cv[3]{};
            for (int j = 0; j < 3; ++j)
                for (int c = 0; c < 6; ++c) cv[j].v[c] = v[j].v[c];
            frame64 fa, fp;
            adaptive_shader<framebuffer<rgb888>, no_depth, Fd, 4> ad(fa.fb, nullptr, sc.lt, sc.spec, 1024, 8);
            ad.set_whole_min_pixels(threshold);
            ASSERT_TRUE(ad.triangle_hook()(0, 1, 2, static_cast<const clip_vertex<6>*>(cv)));
            ASSERT_EQ(rasterize_triangle(v[0], v[1], v[2], rc, ad), status::ok);
            phong_shader<framebuffer<rgb888>, no_depth, Fd, 4> ph(fp.fb, nullptr, sc.lt, sc.spec);
            ASSERT_EQ(rasterize_triangle(v[0], v[1], v[2], rc, ph), status::ok);
            const bool skipped = (size * size - 4) / 2 < threshold;  // the area, pixels
            EXPECT_EQ(ad.whole_triangle(), !skipped) << "size " << size << ", threshold " << threshold;
            if (skipped) {
                EXPECT_TRUE(same_pixels(fa, fp)) << "size " << size;
            } else {
                frame64 fg;
                gouraud_shader<framebuffer<rgb888>, no_depth> g(fg.fb, nullptr);
                ASSERT_EQ(rasterize_triangle(lit[0], lit[1], lit[2], rc, g), status::ok);
                EXPECT_TRUE(same_pixels(fa, fg)) << "size " << size << ", threshold " << threshold;
            }
        }
}
