// The perspective divide and viewport mapping: pixel centres, y flip, rounding, depth, guard band.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "geo_seed.hpp"
#include "geo_support.hpp"
#include "q3d/geometry/viewport.hpp"

using namespace q3d;
using namespace geo_test;

namespace {

screen_vertex<0> project(double x, double y, double z, double w, const viewport& vp, int sub = 4) {
    clip_vertex<0> c{};
    c.pos = v4(x, y, z, w);
    screen_vertex<0> s{};
    EXPECT_TRUE(project_vertex(c, vp, sub, s));
    return s;
}

} // namespace

TEST(GeometryViewport, CornersCentresAndYFlip) {
    const viewport vp{10, 20, 64, 48};
    // NDC (-1, +1) is the top-left corner of the viewport, (+1, -1) its bottom-right corner.
    screen_vertex<0> s = project(-2, 2, 1, 2, vp);
    EXPECT_EQ(s.x, 10 * 16);
    EXPECT_EQ(s.y, 20 * 16);
    s = project(3, -3, 1, 3, vp);
    EXPECT_EQ(s.x, 74 * 16);
    EXPECT_EQ(s.y, 68 * 16);
    // The centre of pixel (0, 0) of the viewport: NDC (-1 + 1/64, 1 - 1/48) -> (x + 0.5, y + 0.5).
    s = project(-1.0 + 1.0 / 64, 1.0 - 1.0 / 48, 0.5, 1, vp);
    EXPECT_EQ(s.x, 10 * 16 + 8);
    EXPECT_EQ(s.y, 20 * 16 + 8);
    // +Y up is smaller screen y.
    EXPECT_LT(project(0, 0.5, 0.5, 1, vp).y, project(0, -0.5, 0.5, 1, vp).y);
}

TEST(GeometryViewport, RoundsToNearestSubpixel) {
    const std::uint32_t seed = geo_test::seed("GeometryViewport.RoundsToNearestSubpixel");
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ndc(-3.0, 3.0), wd(0.01, 300.0), zf(0.0, 1.0);
    for (int sub = 4; sub <= 8; ++sub)
        for (int i = 0; i < 20000; ++i) {
            const viewport vp{i % 7, i % 5, 320, 240};
            const double w = wd(rng);
            clip_vertex<0> c{};
            c.pos = v4(ndc(rng) * w, ndc(rng) * w, zf(rng) * w, w);
            screen_vertex<0> s{};
            ASSERT_TRUE(project_vertex(c, vp, sub, s));
            const double S = std::ldexp(1.0, sub);
            const double X = to_d(c.pos.x), Y = to_d(c.pos.y), Z = to_d(c.pos.z), Wd = to_d(c.pos.w);
            const double rx = (vp.x + (X / Wd + 1) * vp.width / 2) * S, ry = (vp.y + (1 - Y / Wd) * vp.height / 2) * S;
            ASSERT_LE(std::fabs(s.x - rx), 0.5 + 1e-9) << "seed " << seed;
            ASSERT_LE(std::fabs(s.y - ry), 0.5 + 1e-9) << "seed " << seed;
            const double rz = std::fmin(65535.0, std::fmax(0.0, Z / Wd * 65535.0));
            ASSERT_LE(std::fabs(s.z - rz), 0.5 + 1e-9) << "seed " << seed;
        }
}

TEST(GeometryViewport, DepthSaturatesAndWMustBePositive) {
    const viewport vp{0, 0, 64, 48};
    EXPECT_EQ(project(0, 0, -0.25, 1, vp).z, 0);
    EXPECT_EQ(project(0, 0, 1.5, 1, vp).z, 65535);
    EXPECT_EQ(project(0, 0, 0.5, 1, vp).z, 32768);  // 0.5 * 65535 = 32767.5, ties up
    clip_vertex<0> c{};
    c.pos = v4(0, 0, 0, 0);
    screen_vertex<0> s{};
    EXPECT_FALSE(project_vertex(c, vp, 4, s));
    c.pos = v4(0, 0, 0, -1);
    EXPECT_FALSE(project_vertex(c, vp, 4, s));
}

TEST(GeometryViewport, GuardBandFillsTheRasterizerRange) {
    for (int sub = 4; sub <= 8; ++sub) {
        const int r = max_coord_range(sub);
        guard_band g{};
        const viewport vp{0, 0, 320, 240};
        ASSERT_EQ(make_guard_band(sub, vp, g), status::ok);
        // The band [cx - kx/2, cx + kx/2] touches +-R on the side nearer to it.
        EXPECT_EQ(g.kx, 2 * r - 320);
        EXPECT_EQ(g.ky, 2 * r - 240);
        // A point on the guard plane projects to the rasterizer's limit, not beyond.
        const double gx = double(g.kx) / 320.0;  // |X/W| at the band edge
        const screen_vertex<0> s = project(gx, 0, 0.5, 1, vp, sub);
        EXPECT_LE(s.x, max_vertex_raw(sub));
        EXPECT_GE(s.x, (r << sub) - (1 << sub));
    }
    guard_band g{};
    EXPECT_EQ(make_guard_band(4, viewport{0, 0, 0, 10}, g), status::bad_argument);
    EXPECT_EQ(make_guard_band(3, viewport{0, 0, 10, 10}, g), status::bad_argument);
    EXPECT_EQ(make_guard_band(4, viewport{0, 0, 8193, 10}, g), status::viewport_too_large);
    EXPECT_EQ(make_guard_band(4, viewport{0, 0, 8192, 10}, g), status::ok);
    EXPECT_EQ(make_guard_band(4, viewport{100, 0, 8192, 10}, g), status::viewport_too_large);
    EXPECT_EQ(make_guard_band(4, viewport{-8192, -20, 64, 48}, g), status::ok);
    EXPECT_EQ(make_guard_band(4, viewport{-8193, -20, 64, 48}, g), status::viewport_too_large);
}

TEST(GeometryViewport, ClampsToTheRasterizerLimit) {
    // Only a vertex that overshot its guard plane by rounding could get here; it is clamped, never passed on.
    const viewport vp{0, 0, 64, 48};
    const screen_vertex<0> s = project(30000, -30000, 0.5, 1, vp);
    EXPECT_EQ(s.x, max_vertex_raw(4));
    EXPECT_EQ(s.y, max_vertex_raw(4));
}

TEST(GeometryViewport, ThirtyTwoBitProjectionIsTheWideOne) {
    const std::uint32_t seed = geo_test::seed("GeometryViewport.Projection32");
    std::mt19937_64 rng(seed);
    const viewport vps[] = {{0, 0, 240, 240}, {3, -5, 240, 160}, {0, 0, 8192, 8192}, {-20, 30, 1, 1}, {0, 0, 2048, 2048}};
    for (const viewport& vp : vps)
        for (int sub = 4; sub <= 8; ++sub) {
            guard_band g{};
            if (make_guard_band(sub, vp, g) != status::ok) continue;
            const projection32 pc = make_projection32(vp, sub);
            const auto check = [&](const vec4_16& p) {
                screen_position a{}, b{};
                const bool ok_a = project_position(p, pc, a), ok_b = project_position(p, vp, sub, b);
                ASSERT_EQ(ok_a, ok_b);
                ASSERT_EQ(a.x, b.x) << p.x.raw() << " " << p.w.raw() << " sub " << sub << " seed " << seed;
                ASSERT_EQ(a.y, b.y) << p.y.raw() << " " << p.w.raw() << " sub " << sub << " seed " << seed;
                ASSERT_EQ(a.z, b.z) << p.z.raw() << " " << p.w.raw();
            };
            // W at the 32-bit limits, W +- X at the per-draw limits and one beyond.
            for (const std::int32_t w : {1, 2, 3, 65536, (1 << 30) - 1, 1 << 30, INT32_MAX, 0, -1})
                for (const std::int64_t a : {std::int64_t(0), std::int64_t(1), std::int64_t(-1), std::int64_t(pc.limit_x),
                                             std::int64_t(pc.limit_x) + 1, -std::int64_t(pc.limit_x), -std::int64_t(pc.limit_x) - 1,
                                             std::int64_t(pc.limit_y), std::int64_t(pc.limit_y) + 1, std::int64_t(w)}) {
                    const std::int64_t x = a - w, y = w - a;
                    if (x < INT32_MIN || x > INT32_MAX || y < INT32_MIN || y > INT32_MAX) continue;
                    check({q16_16::from_raw(static_cast<std::int32_t>(x)), q16_16::from_raw(static_cast<std::int32_t>(y)),
                           q16_16::from_raw(w / 2), q16_16::from_raw(w)});
                }
            for (int i = 0; i < 100000; ++i) {
                const std::int32_t w = static_cast<std::int32_t>(rng() >> (33 + rng() % 31));
                const auto r = [&] { return static_cast<std::int32_t>(static_cast<std::int64_t>(rng()) >> (32 + rng() % 32)); };
                check({q16_16::from_raw(r()), q16_16::from_raw(r()), q16_16::from_raw(r()), q16_16::from_raw(w)});
            }
        }
}
