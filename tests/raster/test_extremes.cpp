// Extremes: the supported range and viewport per sub_bits, out-of-range input (bad_argument and no
// span), slivers one subpixel wide, triangles spanning the whole range, collinear and repeated vertices.
#include <gtest/gtest.h>

#include <climits>
#include <random>

#include "coverage_check.hpp"
#include "q3d/raster/config.hpp"

using namespace raster_test;
using q3d::rect;
using q3d::status;

namespace {

TEST(RasterExtremes, RangePerSubBits) {
    EXPECT_EQ(q3d::max_coord_range(4), 8192);
    EXPECT_EQ(q3d::max_coord_range(5), 4096);
    EXPECT_EQ(q3d::max_coord_range(6), 4096);
    EXPECT_EQ(q3d::max_coord_range(7), 2048);
    EXPECT_EQ(q3d::max_coord_range(8), 2048);
    EXPECT_EQ(q3d::max_coord_range(3), 0);
    EXPECT_EQ(q3d::max_coord_range(9), 0);
    for (int n = 4; n <= 8; ++n) {
        // The facts.md bound 2w + N <= 30 for the range 2^w.
        int w = 0;
        while ((1 << (w + 1)) <= q3d::max_coord_range(n)) ++w;
        EXPECT_LE(2 * w + n, 30);
        EXPECT_GT(2 * (w + 1) + n, 30);
    }
}

TEST(RasterExtremes, MaximumViewportPerSubBits) {
    for (int n = 4; n <= 8; ++n) {
        const int r = q3d::max_coord_range(n);
        EXPECT_EQ(q3d::validate_viewport(n, r, r), status::ok) << n;
        EXPECT_EQ(q3d::validate_viewport(n, r + 1, r), status::viewport_too_large) << n;
        EXPECT_EQ(q3d::validate_viewport(n, r, r + 1), status::viewport_too_large) << n;
        EXPECT_EQ(q3d::validate_viewport(n, 240, 240), status::ok);
        EXPECT_EQ(q3d::validate_viewport(n, 0, 240), status::bad_argument);
        EXPECT_EQ(q3d::validate_viewport(n, 240, -1), status::bad_argument);
    }
    EXPECT_EQ(q3d::validate_viewport(3, 240, 240), status::bad_argument);
    EXPECT_EQ(q3d::validate_viewport(9, 240, 240), status::bad_argument);
}

TEST(RasterExtremes, MaximumViewportIsRasterizedExactly) {
    // A triangle over the whole largest viewport: rows sampled against the reference.
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t r = q3d::max_coord_range(n), s = std::int64_t(1) << n;
        const pt a{0, 0}, b{r * s, 3}, c{5, r * s};
        q3d::raster_config cfg;
        cfg.sub_bits = n;
        cfg.clip = rect{0, 0, static_cast<int>(r), static_cast<int>(r)};
        cfg.cull = q3d::cull_mode::none;
        long rows = 0;
        bool ok = true;
        const status st = q3d::rasterize_triangle(sv(a.x, a.y), sv(b.x, b.y), sv(c.x, c.y), cfg, [&](const q3d::span<0>& sp) {
            ++rows;
            if (sp.y % 97 != 0) return;
            ok = ok && ref_covered(a, b, c, n, sp.x0, sp.y) && ref_covered(a, b, c, n, sp.x1 - 1, sp.y) &&
                 (sp.x0 == 0 || !ref_covered(a, b, c, n, sp.x0 - 1, sp.y)) &&
                 !ref_covered(a, b, c, n, sp.x1, sp.y);
        });
        EXPECT_EQ(st, status::ok);
        EXPECT_TRUE(ok) << n;
        EXPECT_GE(rows, r - 1);
    }
}

TEST(RasterExtremes, OutOfRangeIsBadArgumentAndDrawsNothing) {
    for (int n = 4; n <= 8; ++n) {
        const std::int32_t lim = q3d::max_vertex_raw(n);
        q3d::raster_config cfg;
        cfg.sub_bits = n;
        cfg.clip = rect{INT_MIN, INT_MIN, INT_MAX, INT_MAX};
        cfg.cull = q3d::cull_mode::none;
        int calls = 0;
        auto count = [&](const q3d::span<0>&) { ++calls; };
        const std::int64_t bad[] = {std::int64_t(lim) + 1, -std::int64_t(lim) - 1, INT32_MAX, INT32_MIN};
        for (std::int64_t v : bad) {
            EXPECT_EQ(q3d::rasterize_triangle(sv(v, 0), sv(0, 100), sv(100, 0), cfg, count), status::bad_argument);
            EXPECT_EQ(q3d::rasterize_triangle(sv(0, 0), sv(0, v), sv(100, 0), cfg, count), status::bad_argument);
            EXPECT_EQ(q3d::rasterize_triangle(sv(0, 0), sv(0, 100), sv(v, v), cfg, count), status::bad_argument);
        }
        // At the limit it is accepted.
        EXPECT_EQ(q3d::rasterize_triangle(sv(-lim, -lim), sv(lim, -lim), sv(-lim, lim), cfg, count), status::ok);
        EXPECT_GT(calls, 0);
        calls = 0;
        // Varyings beyond 16 bits.
        q3d::screen_vertex<2> a{}, b{}, c{};
        b.x = 1000;
        c.y = 1000;
        a.v[1] = 32768;
        EXPECT_EQ(q3d::rasterize_triangle(a, b, c, cfg, [&](const q3d::span<2>&) { ++calls; }), status::bad_argument);
        a.v[1] = -32768;
        EXPECT_EQ(q3d::rasterize_triangle(a, b, c, cfg, [&](const q3d::span<2>&) { ++calls; }), status::bad_argument);
        EXPECT_EQ(calls, 0);
    }
    q3d::raster_config cfg;
    cfg.clip = rect{0, 0, 10, 10};
    for (int n : {-1, 0, 3, 9, 31, INT_MAX}) {
        cfg.sub_bits = n;
        EXPECT_EQ(q3d::rasterize_triangle(sv(0, 0), sv(100, 0), sv(0, 100), cfg, [](const q3d::span<0>&) {}),
                  status::bad_argument);
    }
}

TEST(RasterExtremes, TrianglesSpanningTheWholeRange) {
    std::mt19937 rng(seed("RasterExtremes.WholeRange"));
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t lim = q3d::max_vertex_raw(n), r = q3d::max_coord_range(n);
        std::uniform_int_distribution<std::int64_t> any(-lim, lim), edge(lim - 40, lim);
        // Windows at the centre and at the far corners of the range.
        const rect windows[] = {{-20, -15, 20, 15},
                                {static_cast<int>(r) - 30, static_cast<int>(r) - 30, static_cast<int>(r) + 1,
                                 static_cast<int>(r) + 1},
                                {-static_cast<int>(r) - 1, -static_cast<int>(r) - 1, -static_cast<int>(r) + 30,
                                 -static_cast<int>(r) + 30}};
        for (int i = 0; i < 30; ++i) {
            const pt a{-edge(rng), -edge(rng)}, b{edge(rng), any(rng)}, c{any(rng), edge(rng)};
            for (const rect& w : windows) {
                const coverage_result res = compare_coverage(a, b, c, n, w);
                ASSERT_EQ(res.mismatches, 0) << describe(a, b, c, n);
                ASSERT_TRUE(res.order_ok);
            }
        }
    }
}

TEST(RasterExtremes, SliversOneSubpixelWide) {
    std::mt19937 rng(seed("RasterExtremes.Slivers"));
    const rect clip{0, 0, 64, 64};
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t s = std::int64_t(1) << n, h = s / 2;
        std::uniform_int_distribution<std::int64_t> p(0, 60 * s);
        for (int i = 0; i < 200; ++i) {
            const std::int64_t x = (i % 2) ? p(rng) : (p(rng) / s) * s + h;  // half of them on centres
            const std::int64_t y0 = p(rng), y1 = p(rng), x2 = p(rng);
            // Vertical and slanted slivers one subpixel wide, and a flat one one subpixel tall.
            const pt t[][3] = {{{x, y0}, {x + 1, y1}, {x, y1}},
                               {{x, y0}, {x2, y1}, {x2 + 1, y1}},
                               {{y0, x}, {y1, x + 1}, {y1, x}},
                               {{x, y0}, {x + 1, y0}, {x2, y1}}};
            for (const auto& tr : t) {
                const coverage_result r = compare_coverage(tr[0], tr[1], tr[2], n, clip);
                ASSERT_EQ(r.mismatches, 0) << describe(tr[0], tr[1], tr[2], n);
            }
        }
    }
}

TEST(RasterExtremes, CollinearAndRepeatedVerticesDrawNothing) {
    q3d::raster_config cfg;
    cfg.clip = rect{-100, -100, 100, 100};
    cfg.cull = q3d::cull_mode::none;
    int calls = 0;
    auto count = [&](const q3d::span<0>&) { ++calls; };
    const pt cases[][3] = {{{0, 0}, {0, 0}, {0, 0}},           {{8, 8}, {8, 8}, {800, 8}},
                           {{0, 0}, {160, 160}, {320, 320}}, {{0, 0}, {320, 320}, {160, 160}},
                           {{-800, 8}, {800, 8}, {0, 8}},    {{8, -800}, {8, 800}, {8, 0}},
                           {{5, 7}, {5, 7}, {5, 900}}};
    for (const auto& t : cases)
        for (int n = 4; n <= 8; ++n) {
            cfg.sub_bits = n;
            EXPECT_EQ(q3d::rasterize_triangle(sv(t[0].x, t[0].y), sv(t[1].x, t[1].y), sv(t[2].x, t[2].y), cfg, count),
                      status::ok);
        }
    EXPECT_EQ(calls, 0);
}

TEST(RasterExtremes, SubpixelTrianglesBetweenCentresDrawNothing) {
    // A triangle that contains no pixel centre writes nothing, however it is placed.
    const rect clip{0, 0, 8, 8};
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t s = std::int64_t(1) << n;
        const coverage_result r = compare_coverage({s + 1, s + 1}, {2 * s - 1, s + 1}, {s + 1, 2 * s - 1}, n, clip);
        EXPECT_EQ(r.covered, 0);
        EXPECT_EQ(r.mismatches, 0);
    }
}

TEST(RasterExtremes, EmptyAndInvertedClipDrawNothing) {
    q3d::raster_config cfg;
    cfg.cull = q3d::cull_mode::none;
    int calls = 0;
    for (const rect& clip : {rect{}, rect{10, 10, 5, 20}, rect{10, 10, 20, 5}, rect{INT_MAX, INT_MAX, INT_MIN, INT_MIN}}) {
        cfg.clip = clip;
        EXPECT_EQ(q3d::rasterize_triangle(sv(0, 0), sv(4000, 0), sv(0, 4000), cfg, [&](const q3d::span<0>&) { ++calls; }),
                  status::ok);
    }
    EXPECT_EQ(calls, 0);
}

} // namespace
