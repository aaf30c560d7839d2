// tests/sim/test_meshc.cpp - meshc: the generated headers (compiled into firmware_meshes.cpp at build
// time) hold exactly the simulator's mesh, and render with identical output.
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "firmware_meshes.hpp"
#include "image/image.hpp"
#include "mesh_io/load.hpp"
#include "mesh_io/mesh_opt.hpp"
#include "mesh_io/meshc.hpp"
#include "render/render.hpp"
#include "scenes/scenes.hpp"

namespace {

using namespace q3d::sim;

// A host_mesh holding copies of a flash mesh's arrays (what the firmware would draw).
host_mesh from_flash(const q3d::mesh& m) {
    host_mesh h;
    h.positions.assign(m.positions, m.positions + 3 * m.vertex_count);
    if (m.normals) h.normals.assign(m.normals, m.normals + 3 * m.vertex_count);
    if (m.colors) h.colors.assign(m.colors, m.colors + 3 * m.vertex_count);
    h.indices.assign(m.indices, m.indices + 3 * m.triangle_count);
    h.scale = m.scale;
    return h;
}

void expect_same(const host_mesh& a, const host_mesh& b) {
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.colors, b.colors);
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_EQ(a.scale, b.scale);
}

host_mesh teapot_in_simulator() {
    host_mesh m;
    std::string err;
    EXPECT_TRUE(make_scene_mesh("teapot", 1, m, err)) << err;
    return m;
}

host_mesh bunny_in_simulator() {
    host_mesh m;
    std::vector<std::string> w;
    std::string err;
    EXPECT_TRUE(load_mesh(Q3D_BUNNY_OBJ, m, w, err)) << err;
    return m;
}

// meshc writes the triangles in vertex-cache order (mesh_opt.hpp).
host_mesh cache_ordered(host_mesh m) {
    order_for_vertex_cache(m);
    return m;
}

TEST(SimMeshc, FlashArraysAreTheSimulatorsMesh) {
    expect_same(from_flash(q3d::test_firmware::teapot()), cache_ordered(teapot_in_simulator()));
    expect_same(from_flash(q3d::test_firmware::bunny()), cache_ordered(bunny_in_simulator()));
}

TEST(SimMeshc, LodLevelsAreNestedPrefixesOfOneVertexArray) {
    const q3d::mesh* lods = q3d::test_firmware::bunny_lods();
    ASSERT_EQ(q3d::test_firmware::bunny_lod_count(), 3u);
    const host_mesh full = bunny_in_simulator();
    EXPECT_EQ(lods[0].triangle_count, full.indices.size() / 3);
    EXPECT_EQ(lods[0].vertex_count, full.positions.size() / 3);
    for (std::uint32_t k = 1; k < 3; ++k) {
        EXPECT_EQ(lods[k].positions, lods[0].positions);
        EXPECT_LT(lods[k].vertex_count, lods[k - 1].vertex_count);
        EXPECT_LE(lods[k].triangle_count, lods[k - 1].triangle_count / 4 + 8);  // a quarter, give or take
        for (std::uint32_t i = 0; i < 3 * lods[k].triangle_count; ++i) ASSERT_LT(lods[k].indices[i], lods[k].vertex_count);
    }
}

TEST(SimMeshc, FlashMeshRendersIdentically) {
    const render_options opt;  // the default mode
    for (const auto& [name, sim, flash] :
         {std::tuple{"teapot", cache_ordered(teapot_in_simulator()), from_flash(q3d::test_firmware::teapot())},
          std::tuple{"bunny", cache_ordered(bunny_in_simulator()), from_flash(q3d::test_firmware::bunny())}}) {
        image_rgb a, b;
        std::string err;
        ASSERT_TRUE(render(sim, opt, a, err)) << name << ": " << err;
        ASSERT_TRUE(render(flash, opt, b, err)) << err;
        EXPECT_EQ(hash(a), hash(b)) << name;
    }
}

TEST(SimMeshc, HeaderTextAndSize) {
    host_mesh m;
    m.positions = {0, 0, 0, 16384, 0, 0, 0, 16384, 0};
    m.normals = {0, 0, 16384, 0, 0, 16384, 0, 0, 16384};
    m.indices = {0, 1, 2};
    m.scale = q3d::q16_16::from_raw(98304);
    std::size_t bytes = 0;
    const std::string h = mesh_header(m, "tri", "tri.obj", bytes);
    EXPECT_EQ(bytes, 18u + 18u + 6u);
    for (const char* s : {"#pragma once", "#include \"q3d/mesh.hpp\"", "inline constexpr std::int16_t tri_positions[9]",
                          "inline constexpr std::int16_t tri_normals[9]", "inline constexpr std::uint16_t tri_indices[3]",
                          "inline constexpr q3d::mesh tri = {", "q3d::q16_16::from_raw(98304)", "42 bytes"})
        EXPECT_NE(h.find(s), std::string::npos) << s;
    EXPECT_EQ(h.find("tri_colors"), std::string::npos);
    m.colors = {255, 0, 0, 0, 255, 0, 0, 0, 255};
    const std::string coloured = mesh_header(m, "tri", "tri.obj", bytes);
    EXPECT_EQ(bytes, 18u + 18u + 9u + 6u);
    EXPECT_NE(coloured.find("inline constexpr std::uint8_t tri_colors[9]"), std::string::npos);
    EXPECT_NE(coloured.find("    tri_colors,\n"), std::string::npos);
}

TEST(SimMeshc, NamesMustBeIdentifiers) {
    for (const char* good : {"teapot", "_mesh2", "Bunny_LOD0"}) EXPECT_TRUE(is_valid_mesh_name(good)) << good;
    for (const char* bad : {"", "2fast", "my-mesh", "int", "__x", "_Upper", "a b", "mesh", "q3d"})
        EXPECT_FALSE(is_valid_mesh_name(bad)) << bad;
}

} // namespace
