// Area-weighted vertex normals: cube and sphere vs a double reference, both memory modes, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "geo_seed.hpp"
#include "q3d/geometry/normals.hpp"
#include "q3d/normal.hpp"

using namespace q3d;

namespace {

struct test_mesh {
    std::vector<std::int16_t> pos;
    std::vector<std::uint16_t> idx;
    std::uint32_t vertices() const { return static_cast<std::uint32_t>(pos.size() / 3); }
    std::uint32_t triangles() const { return static_cast<std::uint32_t>(idx.size() / 3); }
};

std::int16_t q14(double v) { return static_cast<std::int16_t>(std::lround(v * 16384.0)); }

// A cube of 8 shared corners, CCW from outside.
test_mesh cube8() {
    test_mesh m;
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 3; ++k) m.pos.push_back(q14(((i >> k) & 1) ? 0.75 : -0.75));
    const std::uint16_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) m.idx.insert(m.idx.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
    return m;
}

// A cube with 4 vertices per face (flat normals).
test_mesh cube24() {
    const test_mesh c = cube8();
    test_mesh m;
    for (size_t t = 0; t < c.idx.size(); t += 6) {
        const auto base = static_cast<std::uint16_t>(m.pos.size() / 3);
        const std::uint16_t q[4] = {c.idx[t], c.idx[t + 1], c.idx[t + 2], c.idx[t + 5]};
        for (std::uint16_t v : q) m.pos.insert(m.pos.end(), {c.pos[3 * v], c.pos[3 * v + 1], c.pos[3 * v + 2]});
        m.idx.insert(m.idx.end(), {base, static_cast<std::uint16_t>(base + 1), static_cast<std::uint16_t>(base + 2), base,
                                   static_cast<std::uint16_t>(base + 2), static_cast<std::uint16_t>(base + 3)});
    }
    return m;
}

// A UV sphere of radius r, CCW from outside, poles shared.
test_mesh sphere(int rings, int segments, double r) {
    test_mesh m;
    const double pi = 3.14159265358979323846;
    m.pos.insert(m.pos.end(), {0, 0, q14(r)});
    for (int i = 1; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double th = pi * i / rings, ph = 2 * pi * j / segments;
            m.pos.insert(m.pos.end(), {q14(r * std::sin(th) * std::cos(ph)), q14(r * std::sin(th) * std::sin(ph)), q14(r * std::cos(th))});
        }
    m.pos.insert(m.pos.end(), {0, 0, q14(-r)});
    const auto at = [&](int i, int j) { return static_cast<std::uint16_t>(1 + (i - 1) * segments + (j % segments)); };
    const auto south = static_cast<std::uint16_t>(m.pos.size() / 3 - 1);
    for (int j = 0; j < segments; ++j) m.idx.insert(m.idx.end(), {0, at(1, j), at(1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i)
        for (int j = 0; j < segments; ++j)
            m.idx.insert(m.idx.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    for (int j = 0; j < segments; ++j) m.idx.insert(m.idx.end(), {at(rings - 1, j), south, at(rings - 1, j + 1)});
    return m;
}

// The same area-weighted sum in double, normalised.
std::vector<double> reference(const test_mesh& m) {
    std::vector<double> acc(m.pos.size(), 0.0);
    for (size_t t = 0; t < m.idx.size(); t += 3) {
        double p[3][3];
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) p[k][c] = m.pos[3 * m.idx[t + k] + c];
        const double a[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
        const double b[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
        const double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) acc[3 * m.idx[t + k] + c] += n[c];
    }
    for (size_t v = 0; v < acc.size(); v += 3) {
        const double l = std::sqrt(acc[v] * acc[v] + acc[v + 1] * acc[v + 1] + acc[v + 2] * acc[v + 2]);
        for (int c = 0; c < 3; ++c) acc[v + c] = l > 0 ? acc[v + c] / l * 16384.0 : (c == 2 ? 16384.0 : 0.0);
    }
    return acc;
}

double worst_vs_reference(const test_mesh& m, const std::vector<std::int16_t>& out) {
    const std::vector<double> ref = reference(m);
    double worst = 0;
    for (size_t i = 0; i < ref.size(); ++i) worst = std::fmax(worst, std::fabs(out[i] - ref[i]));
    return worst;
}

} // namespace

TEST(GeometryNormals, FlatCubeIsExact) {
    const test_mesh m = cube24();
    std::vector<std::int16_t> out(m.pos.size());
    ASSERT_EQ(compute_vertex_normals(m.pos.data(), m.vertices(), m.idx.data(), m.triangles(), out.data()), status::ok);
    for (size_t v = 0; v < out.size(); v += 3) {
        int nonzero = 0;
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(out[v + c] == 0 || std::abs(out[v + c]) == 16384);
            nonzero += out[v + c] != 0;
            // Outward: the sign follows the face's side of the cube.
            if (out[v + c] != 0) {
                EXPECT_EQ(out[v + c] > 0, m.pos[v + c] > 0);
            }
        }
        EXPECT_EQ(nonzero, 1);
    }
}

TEST(GeometryNormals, SharedCubeAndSphereMatchDouble) {
    const test_mesh meshes[] = {cube8(), sphere(12, 24, 0.9), sphere(40, 80, 1.5), sphere(3, 4, 0.01)};
    for (const test_mesh& m : meshes) {
        std::vector<std::int16_t> blocks(m.pos.size()), fast(m.pos.size());
        std::vector<std::int64_t> scratch(m.pos.size());
        ASSERT_EQ(compute_vertex_normals(m.pos.data(), m.vertices(), m.idx.data(), m.triangles(), blocks.data()), status::ok);
        ASSERT_EQ(compute_vertex_normals(m.pos.data(), m.vertices(), m.idx.data(), m.triangles(), fast.data(), scratch.data()),
                  status::ok);
        EXPECT_EQ(blocks, fast);  // both memory modes give the same bits
        const double worst = worst_vs_reference(m, blocks);
        std::printf("normals (%u vertices): worst %.3f LSB vs double\n", m.vertices(), worst);
        EXPECT_LE(worst, 1.0);
    }
    // The sphere's normals point outward along the radius.
    const test_mesh s = sphere(40, 80, 1.5);
    std::vector<std::int16_t> out(s.pos.size());
    ASSERT_EQ(compute_vertex_normals(s.pos.data(), s.vertices(), s.idx.data(), s.triangles(), out.data()), status::ok);
    for (size_t v = 0; v < out.size(); v += 3) {
        const double l = std::sqrt(double(s.pos[v]) * s.pos[v] + double(s.pos[v + 1]) * s.pos[v + 1] + double(s.pos[v + 2]) * s.pos[v + 2]);
        double dot = 0;
        for (int c = 0; c < 3; ++c) dot += s.pos[v + c] / l * out[v + c] / 16384.0;
        EXPECT_GT(dot, 0.999);
    }
}

TEST(GeometryNormals, RandomMeshesMatchDouble) {
    const std::uint32_t seed = geo_test::seed("GeometryNormals.RandomMeshesMatchDouble");
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> c(-32768, 32767);
    double worst = 0;
    for (int iter = 0; iter < 40; ++iter) {
        test_mesh m;
        const int nv = 1 + iter * 5;
        for (int i = 0; i < 3 * nv; ++i) m.pos.push_back(static_cast<std::int16_t>(c(rng)));
        std::uniform_int_distribution<int> vi(0, nv - 1);
        for (int t = 0; t < 3 * nv; ++t) m.idx.push_back(static_cast<std::uint16_t>(vi(rng)));
        std::vector<std::int16_t> out(m.pos.size()), fast(m.pos.size());
        std::vector<std::int64_t> scratch(m.pos.size());
        ASSERT_EQ(compute_vertex_normals(m.pos.data(), m.vertices(), m.idx.data(), m.triangles(), out.data()), status::ok);
        ASSERT_EQ(compute_vertex_normals(m.pos.data(), m.vertices(), m.idx.data(), m.triangles(), fast.data(), scratch.data()),
                  status::ok);
        ASSERT_EQ(out, fast);
        worst = std::fmax(worst, worst_vs_reference(m, out));
        for (std::int16_t n : out) ASSERT_LE(std::abs(n), 16384);
    }
    std::printf("normals of random meshes: worst %.3f LSB vs double (seed %u)\n", worst, seed);
    EXPECT_LE(worst, 1.0);
}

TEST(GeometryNormals, UntouchedAndDegenerateVerticesGetTheDefault) {
    // Vertex 3 is in no triangle; triangle (0, 1, 2) has zero area.
    const std::int16_t pos[] = {0, 0, 0, 100, 0, 0, 200, 0, 0, 5, 5, 5};
    const std::uint16_t idx[] = {0, 1, 2};
    std::int16_t out[12];
    ASSERT_EQ(compute_vertex_normals(pos, 4, idx, 1, out), status::ok);
    for (int v = 0; v < 4; ++v) {
        EXPECT_EQ(out[3 * v], normal_default.x.raw());
        EXPECT_EQ(out[3 * v + 1], normal_default.y.raw());
        EXPECT_EQ(out[3 * v + 2], normal_default.z.raw());
    }
}

TEST(GeometryNormals, BadInputWritesNothing) {
    const test_mesh m = cube8();
    std::vector<std::int16_t> out(m.pos.size(), 1234);
    std::vector<std::uint16_t> bad = m.idx;
    bad[7] = 8;  // out of range
    EXPECT_EQ(compute_vertex_normals(m.pos.data(), m.vertices(), bad.data(), m.triangles(), out.data()), status::bad_argument);
    EXPECT_EQ(compute_vertex_normals(nullptr, m.vertices(), m.idx.data(), m.triangles(), out.data()), status::bad_argument);
    EXPECT_EQ(compute_vertex_normals(m.pos.data(), m.vertices(), nullptr, m.triangles(), out.data()), status::bad_argument);
    EXPECT_EQ(compute_vertex_normals(m.pos.data(), m.vertices(), m.idx.data(), m.triangles(), nullptr), status::bad_argument);
    EXPECT_EQ(compute_vertex_normals(m.pos.data(), 65537, m.idx.data(), m.triangles(), out.data()), status::bad_argument);
    EXPECT_EQ(compute_vertex_normals(m.pos.data(), m.vertices(), m.idx.data(), max_normal_triangles + 1, out.data()),
              status::bad_argument);
    for (std::int16_t v : out) EXPECT_EQ(v, 1234);
    EXPECT_EQ(compute_vertex_normals(nullptr, 0, nullptr, 0, nullptr), status::ok);  // an empty mesh is fine
    // The mesh overload reads the same arrays.
    mesh me{};
    me.positions = m.pos.data();
    me.indices = m.idx.data();
    me.vertex_count = m.vertices();
    me.triangle_count = m.triangles();
    EXPECT_EQ(compute_vertex_normals(me, out.data()), status::ok);
}
