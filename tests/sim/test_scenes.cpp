// tests/sim/test_scenes.cpp - the built-in scenes: valid meshes, consistent outward winding, closed
// where they should be, unit normals, and the fan covering its square exactly once.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "scenes/scenes.hpp"

namespace {

using namespace q3d::sim;

host_mesh scene(const std::string& name, std::uint32_t seed = 1) {
    host_mesh m;
    std::string err;
    EXPECT_TRUE(make_scene_mesh(name, seed, m, err)) << name << ": " << err;
    return m;
}

struct edge_report {
    std::size_t same_direction = 0;  // an edge walked the same way by two triangles: winding conflict
    std::size_t open = 0;            // an edge used once: a border
    std::size_t overused = 0;        // more than two triangles on one edge
};

// Edges between points (vertices at one position count as one point, so the cube's split corners join).
edge_report edges(const host_mesh& m) {
    std::map<std::tuple<int, int, int>, int> point_of;
    std::vector<int> point(m.positions.size() / 3);
    for (std::size_t v = 0; v < point.size(); ++v) {
        const auto key = std::make_tuple(int(m.positions[v * 3]), int(m.positions[v * 3 + 1]), int(m.positions[v * 3 + 2]));
        point[v] = point_of.emplace(key, int(point_of.size())).first->second;
    }
    std::map<std::pair<int, int>, int> directed;
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k)
            ++directed[{point[m.indices[t + std::size_t(k)]], point[m.indices[t + std::size_t((k + 1) % 3)]]}];
    edge_report r;
    for (const auto& [e, n] : directed) {
        if (n > 1) ++r.same_direction;
        const auto back = directed.find({e.second, e.first});
        const int reverse = back == directed.end() ? 0 : back->second;
        if (reverse == 0) ++r.open;
        if (n + reverse > 2) ++r.overused;
    }
    return r;
}

// Signed volume in fitted units (1.0 = 16384): positive when the winding faces outward.
double signed_volume(const host_mesh& m) {
    double v = 0;
    const auto p = [&](std::size_t i, int k) { return m.positions[i * 3 + std::size_t(k)] / 16384.0; };
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const std::size_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
        v += (p(a, 0) * (p(b, 1) * p(c, 2) - p(b, 2) * p(c, 1)) - p(a, 1) * (p(b, 0) * p(c, 2) - p(b, 2) * p(c, 0)) +
              p(a, 2) * (p(b, 0) * p(c, 1) - p(b, 1) * p(c, 0))) / 6;
    }
    return v;
}

void expect_valid(const host_mesh& m, const std::string& name) {
    const std::size_t v = m.positions.size() / 3;
    ASSERT_GT(v, 0u) << name;
    ASSERT_LE(v, 65536u) << name;
    ASSERT_EQ(m.normals.size(), m.positions.size()) << name;
    ASSERT_EQ(m.indices.size() % 3, 0u) << name;
    for (std::uint16_t i : m.indices) ASSERT_LT(i, v) << name;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        ASSERT_NE(m.indices[t], m.indices[t + 1]) << name;
        ASSERT_NE(m.indices[t + 1], m.indices[t + 2]) << name;
        ASSERT_NE(m.indices[t], m.indices[t + 2]) << name;
    }
    for (std::size_t i = 0; i < v; ++i) {
        const double x = m.normals[i * 3], y = m.normals[i * 3 + 1], z = m.normals[i * 3 + 2];
        EXPECT_NEAR(std::sqrt(x * x + y * y + z * z), 16384.0, 1.5) << name << " vertex " << i;
    }
}

TEST(SimScenes, NamesInHelpOrder) {
    EXPECT_EQ(scene_names(), (std::vector<std::string>{"teapot", "sphere", "torus", "cube", "bunny", "fan", "icosphere"}));
    host_mesh m;
    std::string err;
    EXPECT_FALSE(make_scene_mesh("dodecahedron", 1, m, err));
    EXPECT_NE(err.find("dodecahedron"), std::string::npos);
}

TEST(SimScenes, ClosedScenesAreWatertightAndFaceOutward) {
    // Volumes in fitted units: the unit sphere; the cube, stood on a corner, has edge 2/sqrt(3).
    const std::pair<const char*, double> closed[] = {{"sphere", 4.18879}, {"torus", 0}, {"cube", 1.53960}, {"bunny", 0}, {"icosphere", 0}};
    for (const auto& [name, volume] : closed) {
        const host_mesh m = scene(name);
        expect_valid(m, name);
        const edge_report e = edges(m);
        EXPECT_EQ(e.same_direction, 0u) << name;
        EXPECT_EQ(e.open, 0u) << name;
        EXPECT_EQ(e.overused, 0u) << name;
        const double vol = signed_volume(m);
        EXPECT_GT(vol, 0) << name;
        if (volume > 0) EXPECT_NEAR(vol, volume, volume * 0.02) << name;
        for (std::int16_t c : m.positions) EXPECT_LE(std::abs(c), 16384) << name;
    }
}

TEST(SimScenes, NormalsOfSmoothScenesAgreeWithTheirFaces) {
    for (const char* name : {"sphere", "torus", "teapot", "bunny"}) {
        const host_mesh m = scene(name);
        std::size_t against = 0;
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const auto p = [&](std::size_t c, int k) { return double(m.positions[m.indices[t + c] * 3u + std::size_t(k)]); };
            const double e1[3] = {p(1, 0) - p(0, 0), p(1, 1) - p(0, 1), p(1, 2) - p(0, 2)};
            const double e2[3] = {p(2, 0) - p(0, 0), p(2, 1) - p(0, 1), p(2, 2) - p(0, 2)};
            const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
            double d = 0;
            for (std::size_t c = 0; c < 3; ++c)
                for (int k = 0; k < 3; ++k) d += n[k] * m.normals[m.indices[t + c] * 3u + std::size_t(k)];
            if (d <= 0) ++against;
        }
        EXPECT_LE(against, m.indices.size() / 3 / 200) << name << ": triangles facing against their normals";
    }
}

TEST(SimScenes, TeapotIsConsistentlyWoundAndWelded) {
    const host_mesh m = scene("teapot");
    expect_valid(m, "teapot");
    const edge_report e = edges(m);
    EXPECT_EQ(e.same_direction, 0u);
    EXPECT_EQ(e.overused, 0u);
    // Borders: the rim's and lid's edges and where handle and spout meet the body; patch seams are welded.
    EXPECT_LT(e.open, 200u);
    EXPECT_GT(signed_volume(m), 0.5);
    EXPECT_GT(m.indices.size() / 3, 3000u);
}

TEST(SimScenes, FanCoversItsSquareExactlyOnce) {
    for (std::uint32_t seed : {1u, 2u, 12345u}) {
        const host_mesh m = scene("fan", seed);
        expect_valid(m, "fan");
        double area = 0;
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const auto x = [&](std::size_t c) { return double(m.positions[m.indices[t + c] * 3u]); };
            const auto y = [&](std::size_t c) { return double(m.positions[m.indices[t + c] * 3u + 1]); };
            const double a = ((x(1) - x(0)) * (y(2) - y(0)) - (y(1) - y(0)) * (x(2) - x(0))) / 2;
            EXPECT_GT(a, 0) << "seed " << seed << " triangle " << t / 3;
            area += a;
            EXPECT_EQ(m.indices[t], 0);
        }
        EXPECT_DOUBLE_EQ(area, 65534.0 * 65534.0) << "seed " << seed;
        const edge_report e = edges(m);
        EXPECT_EQ(e.same_direction, 0u);
        EXPECT_EQ(e.overused, 0u);
    }
    const host_mesh a = scene("fan", 7), b = scene("fan", 7), c = scene("fan", 8);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_NE(a.positions, c.positions);
}

} // namespace
