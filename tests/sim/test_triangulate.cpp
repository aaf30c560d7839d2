// tests/sim/test_triangulate.cpp - ear clipping: convex, concave, spiral, degenerate and huge polygons.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mesh_io/triangulate.hpp"
#include "q3d_seed.hpp"

namespace {

using namespace q3d::sim;

double area2(const std::vector<raw_vec3>& p, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    return (p[b].x - p[a].x) * (p[c].y - p[a].y) - (p[b].y - p[a].y) * (p[c].x - p[a].x);
}

double polygon_area2(const std::vector<raw_vec3>& p) {
    double s = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const raw_vec3& a = p[i];
        const raw_vec3& b = p[(i + 1) % p.size()];
        s += a.x * b.y - b.x * a.y;
    }
    return s;
}

// Triangulate, then check: n - 2 triangles, none folded, areas summing to the polygon's.
void check_polygon(const std::vector<raw_vec3>& pts) {
    std::vector<std::uint32_t> corners(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) corners[i] = static_cast<std::uint32_t>(i);
    std::vector<std::uint32_t> out;
    triangulate_polygon(pts, corners, out);
    ASSERT_EQ(out.size(), 3 * (pts.size() - 2));
    double sum = 0;
    for (std::size_t t = 0; t < out.size(); t += 3) {
        const double a = area2(pts, out[t], out[t + 1], out[t + 2]);
        EXPECT_GE(a, 0) << "triangle " << t / 3 << " is folded over";
        sum += a;
    }
    EXPECT_NEAR(sum, polygon_area2(pts), 1e-9 * std::fabs(polygon_area2(pts)) + 1e-12);
}

TEST(SimTriangulate, ConvexRegularPolygon) {
    std::vector<raw_vec3> p;
    for (int i = 0; i < 12; ++i) p.push_back({std::cos(i * 0.5235987755982988), std::sin(i * 0.5235987755982988), 0});
    check_polygon(p);
}

TEST(SimTriangulate, Star) {
    std::vector<raw_vec3> p;
    for (int i = 0; i < 20; ++i) {
        const double r = i % 2 ? 0.3 : 1.0, a = i * 0.3141592653589793;
        p.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
    check_polygon(p);
}

TEST(SimTriangulate, CombAndSpiral) {
    // A comb: teeth going up from a base, deeply concave.
    std::vector<raw_vec3> comb = {{0, 0, 0}, {10, 0, 0}, {10, 5, 0}};
    for (int t = 9; t >= 0; --t) {
        comb.push_back({t + 0.8, 5, 0});
        comb.push_back({t + 0.8, 1, 0});
        comb.push_back({t + 0.2, 1, 0});
        comb.push_back({t + 0.2, 5, 0});
    }
    comb.push_back({0, 5, 0});
    check_polygon(comb);
    // A thick spiral strip.
    std::vector<raw_vec3> outer, inner;
    for (int i = 0; i < 60; ++i) {
        const double a = i * 0.2, r = 1 + a * 0.5;
        outer.push_back({(r + 0.4) * std::cos(a), (r + 0.4) * std::sin(a), 0});
        inner.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
    std::vector<raw_vec3> spiral(outer.begin(), outer.end());
    spiral.insert(spiral.end(), inner.rbegin(), inner.rend());
    check_polygon(spiral);
}

TEST(SimTriangulate, ClockwiseInputKeepsItsWinding) {
    // Clockwise seen from +z: every triangle must be clockwise too (negative area in xy).
    const std::vector<raw_vec3> p = {{0, 0, 0}, {0, 2, 0}, {1, 1, 0}, {2, 2, 0}, {2, 0, 0}};
    std::vector<std::uint32_t> corners = {0, 1, 2, 3, 4}, out;
    triangulate_polygon(p, corners, out);
    ASSERT_EQ(out.size(), 9u);
    for (std::size_t t = 0; t < out.size(); t += 3) EXPECT_LE(area2(p, out[t], out[t + 1], out[t + 2]), 0);
}

TEST(SimTriangulate, DegenerateAndSelfIntersectingFinish) {
    std::vector<std::uint32_t> out;
    const std::vector<raw_vec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    triangulate_polygon(line, {0, 1, 2, 3}, out);
    EXPECT_EQ(out.size(), 6u);
    out.clear();
    const std::vector<raw_vec3> bowtie = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
    triangulate_polygon(bowtie, {0, 1, 2, 3}, out);
    EXPECT_EQ(out.size(), 6u);
}

TEST(SimTriangulate, HugePolygonIsFanned) {
    std::vector<raw_vec3> p;
    std::vector<std::uint32_t> corners, out;
    for (int i = 0; i < 5000; ++i) {
        p.push_back({std::cos(i * 0.001256), std::sin(i * 0.001256), 0});
        corners.push_back(static_cast<std::uint32_t>(i));
    }
    EXPECT_FALSE(triangulate_polygon(p, corners, out));  // false: the fan fallback was used
    EXPECT_EQ(out.size(), 3u * 4998u);
}

TEST(SimTriangulate, RandomStarShapedPolygons) {
    std::mt19937 rng(q3d_test::seed("SimTriangulate.RandomStarShapedPolygons"));
    std::uniform_real_distribution<double> radius(0.1, 1.0);
    for (int k = 0; k < 200; ++k) {
        const int n = 4 + k % 60;
        std::vector<raw_vec3> p;
        for (int i = 0; i < n; ++i) {
            const double a = 6.283185307179586 * i / n, r = radius(rng);
            p.push_back({r * std::cos(a), r * std::sin(a), 0});
        }
        check_polygon(p);
    }
}

} // namespace
