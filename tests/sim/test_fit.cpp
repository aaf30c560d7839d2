// tests/sim/test_fit.cpp - fitting into q2_14: centring and scale, welding on the grid, dropped
// degenerate triangles, vertex clustering past 65536 vertices, file vs computed normals.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mesh_io/fit.hpp"
#include "mesh_io/normals.hpp"

namespace {

using namespace q3d::sim;

raw_mesh quad(double x0, double y0, double size) {
    raw_mesh m;
    m.positions = {{x0, y0, 0}, {x0 + size, y0, 0}, {x0 + size, y0 + size, 0}, {x0, y0 + size, 0}};
    m.triangles = {0, 1, 2, 0, 2, 3};
    return m;
}

TEST(SimFit, CentresAndScalesIntoUnitRange) {
    host_mesh out;
    std::vector<std::string> w;
    std::string err;
    ASSERT_TRUE(fit_mesh(quad(100, 200, 50), "q", out, w, err)) << err;
    EXPECT_EQ(out.positions, (std::vector<std::int16_t>{-16384, -16384, 0, 16384, -16384, 0, 16384, 16384, 0,
                                                         -16384, 16384, 0}));
    EXPECT_EQ(out.scale.raw(), 25 * 65536);
    EXPECT_TRUE(w.empty());
    ASSERT_EQ(out.normals.size(), 12u);
    for (std::size_t v = 0; v < 4; ++v) EXPECT_EQ(out.normals[v * 3 + 2], 16384);
}

TEST(SimFit, TinyFeaturesMergeWithAWarning) {
    raw_mesh m = quad(0, 0, 1);
    // A sliver triangle far below the q2_14 step (1/16384 of the half-size).
    m.positions.push_back({0.5, 0.5, 0});
    m.positions.push_back({0.5 + 1e-7, 0.5, 0});
    m.positions.push_back({0.5, 0.5 + 1e-7, 0});
    m.triangles.insert(m.triangles.end(), {4, 5, 6});
    host_mesh out;
    std::vector<std::string> w;
    std::string err;
    ASSERT_TRUE(fit_mesh(m, "sliver", out, w, err)) << err;
    EXPECT_EQ(out.indices.size(), 6u);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("1/16384"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("1 triangles collapsed"), std::string::npos) << w[0];
}

TEST(SimFit, ExactDuplicatesWeldWithoutAWarning) {
    raw_mesh m = quad(0, 0, 1);
    m.positions.push_back(m.positions[0]);  // the same corner written twice, as per-face exporters do
    m.triangles[3] = 4;
    host_mesh out;
    std::vector<std::string> w;
    std::string err;
    ASSERT_TRUE(fit_mesh(m, "dup", out, w, err)) << err;
    EXPECT_EQ(out.positions.size() / 3, 4u);
    EXPECT_TRUE(w.empty()) << w.front();
}

TEST(SimFit, HugeAndTinyModelsKeepTheirShape) {
    host_mesh out;
    std::vector<std::string> w;
    std::string err;
    ASSERT_TRUE(fit_mesh(quad(0, 0, 1e9), "big", out, w, err)) << err;
    EXPECT_EQ(out.scale, q3d::q16_16::max());
    EXPECT_TRUE(w.empty());  // the render ignores the scale; meshc warns with scale_note
    EXPECT_NE(out.scale_note.find("saturates"), std::string::npos);
    w.clear();
    ASSERT_TRUE(fit_mesh(quad(0, 0, 1e-9), "small", out, w, err)) << err;
    EXPECT_EQ(out.positions[3], 16384);
    EXPECT_TRUE(w.empty());
    EXPECT_NE(out.scale_note.find("below q16_16's step"), std::string::npos);
}

TEST(SimFit, AllVerticesAtOnePointIsAnError) {
    raw_mesh m;
    m.positions = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
    m.triangles = {0, 1, 2};
    host_mesh out;
    std::vector<std::string> w;
    std::string err;
    EXPECT_FALSE(fit_mesh(m, "dot.obj", out, w, err));
    EXPECT_EQ(err.rfind("dot.obj: ", 0), 0u) << err;
}

TEST(SimFit, MoreThan65536VerticesAreSimplified) {
    // A 400 x 400 grid: 160801 vertices, 320000 triangles.
    raw_mesh m;
    const int n = 400;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) m.positions.push_back({double(i), double(j), std::sin(i * 0.05) * 10});
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = std::uint32_t(j * (n + 1) + i), b = a + 1, c = a + n + 2, d = a + n + 1;
            m.triangles.insert(m.triangles.end(), {a, b, c, a, c, d});
        }
    host_mesh out;
    std::vector<std::string> w;
    std::string err;
    ASSERT_TRUE(fit_mesh(m, "scan.stl", out, w, err)) << err;
    EXPECT_LE(out.positions.size() / 3, 65536u);
    EXPECT_GT(out.positions.size() / 3, 10000u);
    for (std::uint16_t i : out.indices) ASSERT_LT(i, out.positions.size() / 3);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("160801 vertices exceed the 65536"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("simplified to"), std::string::npos) << w[0];
    EXPECT_GT(out.indices.size() / 3, 100000u);  // the budget is used, not a fraction of it
}

TEST(SimFit, ATriangleSoupBeyondTheBudgetStillFits) {
    // 70000 separate triangles (210000 vertices, no shared edge): whatever reduces them, the result fits
    // 16-bit indices and keeps triangles.
    raw_mesh m;
    for (std::uint32_t t = 0; t < 70000; ++t) {
        const double x = t % 280, y = double(t / 280);
        m.positions.insert(m.positions.end(), {{x, y, 0}, {x + 0.8, y, 0}, {x, y + 0.8, 0.1}});
        m.triangles.insert(m.triangles.end(), {3 * t, 3 * t + 1, 3 * t + 2});
    }
    host_mesh out;
    std::vector<std::string> w;
    std::string err;
    ASSERT_TRUE(fit_mesh(m, "soup.stl", out, w, err)) << err;
    EXPECT_LE(out.positions.size() / 3, 65536u);
    EXPECT_GT(out.indices.size() / 3, 1000u);
    for (std::uint16_t i : out.indices) ASSERT_LT(i, out.positions.size() / 3);
    ASSERT_FALSE(w.empty());
    EXPECT_NE(w[0].find("210000 vertices exceed the 65536"), std::string::npos) << w[0];
}

TEST(SimFit, FileNormalsAreNormalisedAndSplitVertices) {
    raw_mesh m = quad(0, 0, 2);
    m.normals = {{0, 0, 5}, {3, 0, 4}};
    m.corner_normals = {0, 0, 0, 1, 1, 1};  // the same corners 0 and 2 get two normals
    host_mesh out;
    std::vector<std::string> w;
    std::string err;
    ASSERT_TRUE(fit_mesh(m, "n", out, w, err)) << err;
    EXPECT_EQ(out.positions.size() / 3, 6u);
    ASSERT_EQ(out.normals.size(), 18u);
    EXPECT_EQ(out.normals[2], 16384);
    EXPECT_EQ(out.normals[9], static_cast<std::int16_t>(std::lround(0.6 * 16384)));
    EXPECT_EQ(out.normals[11], static_cast<std::int16_t>(std::lround(0.8 * 16384)));
}

TEST(SimFit, MissingNormalsOnSomeCornersMeansComputed) {
    raw_mesh m = quad(0, 0, 2);
    m.normals = {{1, 0, 0}};
    m.corner_normals = {0, 0, 0, -1, -1, -1};
    host_mesh out;
    std::vector<std::string> w;
    std::string err;
    ASSERT_TRUE(fit_mesh(m, "n", out, w, err)) << err;
    EXPECT_EQ(out.positions.size() / 3, 4u);
    EXPECT_EQ(w.size(), 1u);
    for (std::size_t v = 0; v < 4; ++v) EXPECT_EQ(out.normals[v * 3 + 2], 16384);
}

TEST(SimNormals, UnitLengthWithinOneStep) {
    host_mesh m;
    m.positions = {0, 0, 0, 16384, 0, 3000, 0, 16384, -7000, 9000, 9000, 16384};
    m.indices = {0, 1, 2, 1, 3, 2};
    compute_normals(m);
    for (std::size_t v = 0; v < 4; ++v) {
        const double x = m.normals[v * 3], y = m.normals[v * 3 + 1], z = m.normals[v * 3 + 2];
        EXPECT_NEAR(std::sqrt(x * x + y * y + z * z), 16384.0, 1.0);
    }
}

} // namespace
