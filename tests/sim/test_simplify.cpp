// tests/sim/test_simplify.cpp - meshoptimizer on fitted meshes: simplification keeps the picture
// (PSNR against the full mesh), vertex-cache order keeps the surface, levels of detail nest.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "mesh_io/load.hpp"
#include "mesh_io/mesh_opt.hpp"
#include "render/reduction.hpp"
#include "scenes/scenes.hpp"

namespace {

using namespace q3d::sim;

host_mesh bunny() {
    host_mesh m;
    std::string err;
    EXPECT_TRUE(make_scene_mesh("bunny", 1, m, err)) << err;
    return m;
}

// The triangles as sorted position triples, each rotated to start at its smallest corner.
std::vector<std::array<std::int16_t, 9>> surface(const host_mesh& m) {
    std::vector<std::array<std::int16_t, 9>> s;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        std::array<std::array<std::int16_t, 3>, 3> c;
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                c[std::size_t(k)][std::size_t(j)] = m.positions[m.indices[t + std::size_t(k)] * 3u + std::size_t(j)];
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        s.push_back({c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2]});
    }
    std::sort(s.begin(), s.end());
    return s;
}

TEST(SimSimplify, BunnyKeepsThePicture) {
    // The built-in bunny has 3674 triangles. Measured (q3d-sim render --mesh host_sim/assets/bunny.obj
    // --max-triangles N): 1000 -> 27.6 dB, 1500 -> 30.1 dB, 2000 -> 32.7 dB.
    const host_mesh full = bunny();
    for (const auto& [triangles, min_db] : {std::pair{1000u, 27.5}, std::pair{1500u, 30.0}}) {
        double error = 0, psnr = 0;
        std::string err;
        const std::vector<std::uint16_t> kept = simplified_indices(full, triangles, 0, error);
        EXPECT_LE(kept.size() / 3, triangles);
        EXPECT_GT(kept.size() / 3, triangles * 9 / 10);
        EXPECT_GT(error, 0.0);
        EXPECT_LT(error, 0.02);
        ASSERT_TRUE(reduction_psnr(full, kept, reduction_view(full), 1.0, psnr, err)) << err;
        EXPECT_GE(psnr, min_db) << triangles;
    }
}

TEST(SimSimplify, ErrorBoundStopsTheSimplifier) {
    const host_mesh full = bunny();
    double loose = 0, tight = 0;
    const std::size_t a = simplified_indices(full, 0, 0.02, loose).size();
    const std::size_t b = simplified_indices(full, 0, 0.002, tight).size();
    EXPECT_LE(loose, 0.02);
    EXPECT_LE(tight, 0.002);
    EXPECT_LT(a, b);
    EXPECT_LT(b, full.indices.size());
}

TEST(SimSimplify, SimplifiedMeshDropsUnusedVertices) {
    const host_mesh full = bunny();
    host_mesh out;
    simplify_report r;
    simplify_mesh(full, 500, 0, out, r);
    EXPECT_EQ(r.triangles_before, full.indices.size() / 3);
    EXPECT_EQ(r.triangles_after, out.indices.size() / 3);
    EXPECT_EQ(r.vertices_after, out.positions.size() / 3);
    EXPECT_EQ(out.normals.size(), out.positions.size());
    std::vector<char> used(out.positions.size() / 3, 0);
    for (std::uint16_t i : out.indices) used[i] = 1;
    EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);
}

TEST(SimSimplify, CacheOrderKeepsTheSurface) {
    host_mesh m = bunny();
    const auto before = surface(m);
    order_for_vertex_cache(m);
    EXPECT_EQ(surface(m), before);
    // Vertices are numbered by first use.
    std::uint32_t next = 0;
    for (std::uint16_t i : m.indices) {
        ASSERT_LE(i, next);
        if (i == next) ++next;
    }
}

TEST(SimSimplify, LevelsNestAndEachQuartersTheTriangles) {
    const host_mesh full = bunny();
    const lod_chain c = make_lods(full, 4);
    ASSERT_EQ(c.indices.size(), 4u);
    EXPECT_EQ(surface(lod_level(c, 0)), surface(full));
    for (std::size_t k = 1; k < 4; ++k) {
        EXPECT_LE(c.indices[k].size(), c.indices[k - 1].size() / 4 + 24) << k;
        EXPECT_LT(c.vertex_count[k], c.vertex_count[k - 1]);
        EXPECT_GE(c.error[k], c.error[k - 1]);
        for (std::uint16_t i : c.indices[k]) ASSERT_LT(i, c.vertex_count[k]);
    }
}

} // namespace

TEST(SimSimplify, LevelsNeverLoseEveryTriangle) {
    host_mesh ico;
    std::string err;
    ASSERT_TRUE(make_scene_mesh("icosphere", 1, ico, err)) << err;
    const lod_chain c = make_lods(ico, 8);  // 80 triangles: the simplifier empties the sphere by level 3
    ASSERT_EQ(c.indices.size(), 8u);
    for (std::size_t k = 0; k < 8; ++k) EXPECT_GE(c.indices[k].size(), 3u) << k;
    EXPECT_EQ(c.indices[7], c.indices[6]);
}
