// The built-in meshes (q3d/meshes/): winding, normals, shared vertices, unit radius.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <utility>
#include <vector>

#include "q3d/meshes/cube.hpp"
#include "q3d/meshes/icosphere.hpp"

namespace {

std::int64_t p(const q3d::mesh& m, std::uint32_t v, int c) { return m.positions[3 * v + c]; }

// Every triangle's geometric normal points away from the origin (counter-clockwise from outside), and
// every undirected edge is shared by exactly two triangles, once in each direction (closed, oriented).
void expect_closed_outward(const q3d::mesh& m) {
    std::map<std::pair<int, int>, int> directed;
    for (std::uint32_t t = 0; t < m.triangle_count; ++t) {
        const std::uint16_t* i = m.indices + 3 * t;
        std::int64_t e1[3], e2[3], c[3];
        for (int k = 0; k < 3; ++k) {
            ASSERT_LT(i[k], m.vertex_count);
            e1[k] = p(m, i[1], k) - p(m, i[0], k);
            e2[k] = p(m, i[2], k) - p(m, i[0], k);
            c[k] = p(m, i[0], k) + p(m, i[1], k) + p(m, i[2], k);
        }
        const std::int64_t n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                   e1[0] * e2[1] - e1[1] * e2[0]};
        ASSERT_GT(n[0] * c[0] + n[1] * c[1] + n[2] * c[2], 0) << "triangle " << t;
        for (int k = 0; k < 3; ++k) ++directed[{i[k], i[(k + 1) % 3]}];
    }
    for (const auto& [e, count] : directed) {
        EXPECT_EQ(count, 1) << e.first << "-" << e.second;
        EXPECT_EQ(directed.count({e.second, e.first}), 1u) << e.first << "-" << e.second;
    }
}

TEST(Meshes, CubeIsClosedWithFaceNormals) {
    const q3d::mesh m = q3d::meshes::cube();
    EXPECT_EQ(m.vertex_count, 24u);
    EXPECT_EQ(m.triangle_count, 12u);
    for (std::uint32_t v = 0; v < m.vertex_count; ++v) {
        int on_face = 0;
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(std::abs(p(m, v, c)), 16384);
            // The normal is the axis on which the vertex sits at the normal's sign.
            if (m.normals[3 * v + c] != 0) {
                EXPECT_EQ(m.normals[3 * v + c], m.positions[3 * v + c]);
                ++on_face;
            }
        }
        EXPECT_EQ(on_face, 1);
    }
    // Positions repeat per face, so check closure on positions welded by value.
    std::vector<std::uint16_t> welded(3 * m.triangle_count);
    for (std::uint32_t k = 0; k < 3 * m.triangle_count; ++k) {
        const std::uint32_t v = m.indices[k];
        std::uint32_t first = v;
        for (std::uint32_t u = 0; u < v; ++u)
            if (p(m, u, 0) == p(m, v, 0) && p(m, u, 1) == p(m, v, 1) && p(m, u, 2) == p(m, v, 2)) {
                first = u;
                break;
            }
        welded[k] = static_cast<std::uint16_t>(first);
    }
    q3d::mesh w = m;
    w.indices = welded.data();
    expect_closed_outward(w);
}

TEST(Meshes, IcosphereIsClosedUnitAndShared) {
    int worst = 0;
    for (int f = 1; f <= 16; ++f) {
        const std::uint32_t nv = q3d::meshes::icosphere_vertex_count(f), nt = q3d::meshes::icosphere_triangle_count(f);
        std::vector<std::int16_t> pos(3 * nv, 0x7777), nrm(3 * nv);
        std::vector<std::uint16_t> idx(3 * nt);
        q3d::mesh m{};
        ASSERT_EQ(q3d::meshes::make_icosphere(f, pos.data(), nrm.data(), idx.data(), nv, nt, m), q3d::status::ok);
        ASSERT_EQ(m.vertex_count, nv);
        ASSERT_EQ(m.triangle_count, nt);
        expect_closed_outward(m);
        std::map<std::vector<std::int16_t>, int> seen;
        for (std::uint32_t v = 0; v < nv; ++v) {
            const std::int64_t r2 = p(m, v, 0) * p(m, v, 0) + p(m, v, 1) * p(m, v, 1) + p(m, v, 2) * p(m, v, 2);
            // |p| within 1 LSB of 16384: |r2 - 16384^2| <= 2 * 16384 + 1.
            const int dev = static_cast<int>(std::llabs(r2 - 16384LL * 16384) / 16384);
            worst = dev > worst ? dev : worst;
            EXPECT_LE(std::llabs(r2 - 16384LL * 16384), 2 * 16384 + 1) << "f " << f << " vertex " << v;
            for (int c = 0; c < 3; ++c) EXPECT_EQ(nrm[3 * v + c], pos[3 * v + c]);
            ++seen[{pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]}];
        }
        EXPECT_EQ(seen.size(), nv) << "every vertex written once, no duplicates, f " << f;
    }
    std::printf("icosphere: |p|^2 within %d / 16384 LSB^2 of 16384^2 (frequencies 1..16)\n", worst);
}

TEST(Meshes, IcosphereRejectsBadRequestsWithoutWriting) {
    std::int16_t pos[3 * 42] = {};
    std::uint16_t idx[3 * 80] = {};
    q3d::mesh m{};
    m.vertex_count = 7;
    EXPECT_EQ(q3d::meshes::make_icosphere(0, pos, nullptr, idx, 42, 80, m), q3d::status::bad_argument);
    EXPECT_EQ(q3d::meshes::make_icosphere(81, pos, nullptr, idx, 42, 80, m), q3d::status::bad_argument);
    EXPECT_EQ(q3d::meshes::make_icosphere(2, nullptr, nullptr, idx, 42, 80, m), q3d::status::bad_argument);
    EXPECT_EQ(q3d::meshes::make_icosphere(2, pos, nullptr, idx, 41, 80, m), q3d::status::buffer_too_small);
    EXPECT_EQ(q3d::meshes::make_icosphere(2, pos, nullptr, idx, 42, 79, m), q3d::status::buffer_too_small);
    EXPECT_EQ(m.vertex_count, 7u);
    for (std::int16_t v : pos) EXPECT_EQ(v, 0);
    ASSERT_EQ(q3d::meshes::make_icosphere(2, pos, nullptr, idx, 42, 80, m), q3d::status::ok);
    EXPECT_EQ(m.normals, nullptr);
}

TEST(Meshes, LargestIcosphereFitsSixteenBitIndices) {
    const int f = q3d::meshes::icosphere_max_frequency;
    EXPECT_LE(q3d::meshes::icosphere_vertex_count(f), 65536u);
    EXPECT_GT(q3d::meshes::icosphere_vertex_count(f + 1), 65536u);
}

} // namespace
