// Homogeneous clipping: new-vertex accuracy vs double, shared edges cut identically, varyings
// interpolated linearly, polygons inside every plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "geo_seed.hpp"
#include "geo_support.hpp"
#include "q3d/geometry/clip.hpp"
#include "q3d/geometry/viewport.hpp"

using namespace q3d;
using namespace geo_test;

namespace {

clip_planes test_planes() {
    const viewport vp{0, 0, 320, 240};
    guard_band g{};
    EXPECT_EQ(make_guard_band(4, vp, g), status::ok);
    return view_volume_planes(vp, g);
}

clip_vertex<2> random_vertex(std::mt19937& rng, double range) {
    std::uniform_real_distribution<double> c(-range, range), w(-range / 4, range);
    std::uniform_int_distribution<int> var(-32767, 32767);
    clip_vertex<2> v{};
    v.pos = v4(c(rng), c(rng), c(rng), w(rng));
    v.v[0] = var(rng);
    v.v[1] = var(rng);
    return v;
}

} // namespace

TEST(GeometryClip, NewVerticesMatchTheExactIntersection) {
    const std::uint32_t seed = geo_test::seed("GeometryClip.NewVerticesMatchTheExactIntersection");
    std::mt19937 rng(seed);
    const clip_plane near_plane{0, 0, 1, 0};
    double worst_short = 0, worst_long = 0;
    for (int i = 0; i < 200000; ++i) {
        const double range = (i % 2) ? 30000.0 : 8.0;  // edges up to 2^32 raw long, and short ones
        clip_vertex<2> a = random_vertex(rng, range), b = random_vertex(rng, range);
        std::int64_t da = plane_distance(near_plane, a.pos), db = plane_distance(near_plane, b.pos);
        if ((da >= 0) == (db >= 0)) continue;
        if (da < 0) {
            std::swap(a, b);
            std::swap(da, db);
        }
        const clip_vertex<2> c = geo::cut_edge(a, b, da, db);
        const double t = double(da) / double(da - db);
        const std::int32_t ra[6] = {a.pos.x.raw(), a.pos.y.raw(), a.pos.z.raw(), a.pos.w.raw(), a.v[0], a.v[1]};
        const std::int32_t rb[6] = {b.pos.x.raw(), b.pos.y.raw(), b.pos.z.raw(), b.pos.w.raw(), b.v[0], b.v[1]};
        const std::int32_t rc[6] = {c.pos.x.raw(), c.pos.y.raw(), c.pos.z.raw(), c.pos.w.raw(), c.v[0], c.v[1]};
        for (int k = 0; k < 6; ++k) {
            const double ref = ra[k] + t * (double(rb[k]) - ra[k]);
            const double err = std::fabs(rc[k] - ref);
            const double len = std::fabs(double(rb[k]) - ra[k]);
            // Documented bound: 0.5 LSB + |O - I| * 2^-29.
            ASSERT_LE(err, 0.5 + len * std::ldexp(1.0, -29) + 1e-6) << "component " << k << " seed " << seed;
            (range > 100 ? worst_long : worst_short) = std::fmax(range > 100 ? worst_long : worst_short, err);
        }
        // On the near plane up to the same rounding (the projection saturates depth, so z = -1 is harmless).
        EXPECT_LE(std::abs(c.pos.z.raw()), 1 + static_cast<int>(std::fabs(double(b.pos.z.raw()) - a.pos.z.raw()) * std::ldexp(1.0, -29)));
    }
    std::printf("cut_edge: worst error %.3f LSB on edges < 2^20 raw, %.3f LSB on edges up to 2^32 raw\n", worst_short,
                worst_long);
}

TEST(GeometryClip, SharedEdgesAreCutIdentically) {
    // The edge a-b walked a->b in one triangle and b->a in its neighbour gives bit-identical new
    // vertices for every plane; clip_triangle chains such passes over identical sub-edges, so the
    // property carries through all six planes.
    const std::uint32_t seed = geo_test::seed("GeometryClip.SharedEdgesAreCutIdentically");
    std::mt19937 rng(seed);
    const clip_planes planes = test_planes();
    int cuts = 0;
    for (int i = 0; i < 50000; ++i) {
        const double range = (i % 2) ? 30000.0 : 20.0;
        const clip_vertex<2> a = random_vertex(rng, range), b = random_vertex(rng, range), c = random_vertex(rng, range),
                             d = random_vertex(rng, range);
        for (int p = 0; p < planes.count; ++p) {
            const clip_plane& pl = planes.plane[p];
            const bool a_in = plane_distance(pl, a.pos) >= 0, b_in = plane_distance(pl, b.pos) >= 0;
            if (a_in == b_in) continue;
            const clip_vertex<2> t1[3] = {a, b, c}, t2[3] = {b, a, d};
            clip_vertex<2> o1[max_clip_capacity], o2[max_clip_capacity];
            ASSERT_GT(geo::clip_against(pl, t1, 3, o1), 0);
            ASSERT_GT(geo::clip_against(pl, t2, 3, o2), 0);
            // Edge 0 is a->b (resp. b->a): its cut follows the start vertex when that one is inside.
            const clip_vertex<2>& c1 = o1[a_in ? 1 : 0];
            const clip_vertex<2>& c2 = o2[b_in ? 1 : 0];
            ASSERT_EQ(c1.pos, c2.pos) << "plane " << p << " seed " << seed << " case " << i;
            ASSERT_EQ(c1.v[0], c2.v[0]);
            ASSERT_EQ(c1.v[1], c2.v[1]);
            ++cuts;
        }
    }
    EXPECT_GT(cuts, 10000);
}

TEST(GeometryClip, PolygonsLieInsideEveryPlane) {
    const std::uint32_t seed = geo_test::seed("GeometryClip.PolygonsLieInsideEveryPlane");
    std::mt19937 rng(seed);
    const clip_planes planes = test_planes();
    int max_n = 0;
    for (int i = 0; i < 50000; ++i) {
        const double range = (i % 3 == 0) ? 30000.0 : 40.0;
        const clip_vertex<2> a = random_vertex(rng, range), b = random_vertex(rng, range), c = random_vertex(rng, range);
        clip_vertex<2> out[max_clip_capacity];
        const unsigned m = outcode(planes, a.pos) | outcode(planes, b.pos) | outcode(planes, c.pos);
        const int n = clip_triangle(a, b, c, planes, m, out);
        ASSERT_TRUE(n == 0 || (n >= 3 && n <= max_clip_vertices)) << n;
        max_n = std::max(max_n, n);
        for (int k = 0; k < n; ++k)
            for (int p = 0; p < planes.count; ++p) {
                // Inside up to the rounding of the cut: a few raw LSB times the plane's coefficients.
                const std::int64_t d = plane_distance(planes.plane[p], out[k].pos);
                const clip_plane& pl = planes.plane[p];
                const std::int64_t slack = 8 * (std::abs(pl.a) + std::abs(pl.b) + std::abs(pl.c) + std::abs(pl.d));
                ASSERT_GE(d, -slack) << "plane " << p << " seed " << seed;
            }
        for (int k = 0; k < n; ++k) {
            ASSERT_LE(std::abs(out[k].v[0]), 32767);
            ASSERT_LE(std::abs(out[k].v[1]), 32767);
        }
    }
    std::printf("clip_triangle: up to %d vertices seen (limit %d)\n", max_n, max_clip_vertices);
}

TEST(GeometryClip, InsideUntouchedOutsideGone) {
    const clip_planes planes = test_planes();
    clip_vertex<2> a{v4(-0.5, -0.5, 0.5, 1), {1, 2}}, b{v4(0.5, -0.5, 0.5, 1), {3, 4}}, c{v4(0, 0.5, 0.5, 1), {5, 6}};
    clip_vertex<2> out[max_clip_capacity];
    ASSERT_EQ(clip_triangle(a, b, c, planes, 0x3Fu, out), 3);
    EXPECT_EQ(out[0].pos, a.pos);
    EXPECT_EQ(out[1].pos, b.pos);
    EXPECT_EQ(out[2].pos, c.pos);
    EXPECT_EQ(out[2].v[1], 6);
    a.pos.z = b.pos.z = c.pos.z = q16(-0.1);  // all behind the near plane
    EXPECT_EQ(clip_triangle(a, b, c, planes, 0x3Fu, out), 0);
}

TEST(GeometryClip, VaryingsAreLinearInClipSpace) {
    // Edge from z = 1 to z = -3 (w = 1): cut at t = 1/4; varyings 1000 -> 5000 give 2000 there.
    const clip_planes planes = test_planes();
    const clip_vertex<1> a{v4(0, 0, 1, 1), {1000}}, b{v4(0.5, 0, -3, 1), {5000}}, c{v4(0, 0.5, 1, 1), {1000}};
    clip_vertex<1> out[max_clip_capacity];
    const int n = clip_triangle(a, b, c, planes, 1u, out);
    ASSERT_EQ(n, 4);
    bool seen = false;
    for (int k = 0; k < n; ++k)
        if (out[k].pos.x == q16(0.125) && out[k].pos.y.raw() == 0) {
            EXPECT_EQ(out[k].v[0], 2000);
            EXPECT_EQ(out[k].pos.z.raw(), 0);
            seen = true;
        }
    EXPECT_TRUE(seen);
}
