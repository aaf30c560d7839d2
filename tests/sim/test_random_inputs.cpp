// tests/sim/test_random_inputs.cpp - a seeded sweep of mutated and random files through the built-in
// loaders and assimp (the libFuzzer targets explore the built-in ones further in CI): every input gives
// a valid mesh or a located error.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "mesh_io/assimp_read.hpp"
#include "mesh_io/fit.hpp"
#include "mesh_io/load.hpp"
#include "q3d_seed.hpp"
#include "scenes/assets.hpp"

namespace {

using namespace q3d::sim;

void expect_valid_mesh(const host_mesh& m) {
    const std::size_t v = m.positions.size() / 3;
    ASSERT_GT(v, 0u);
    ASSERT_LE(v, 65536u);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (std::uint16_t i : m.indices) ASSERT_LT(i, v);
}

void expect_valid_or_error(const std::string& data, mesh_format f, const char* name) {
    host_mesh m;
    std::vector<std::string> w;
    std::string err;
    if (!load_mesh_data(data, f, name, m, w, err)) {
        EXPECT_EQ(err.rfind(name, 0), 0u) << err;  // "NAME:LINE: reason" or "NAME: reason"
        return;
    }
    expect_valid_mesh(m);
}

// Through assimp with a 2 s limit (the files it loops on would take the default 10 s each).
void expect_valid_or_error_via_assimp(const std::string& data, const char* name, int& stopped) {
    raw_mesh raw;
    host_mesh m;
    std::vector<std::string> w;
    std::string err;
    if (!parse_with_assimp(data, name, mesh_selection::all, raw, w, err, 2.0) || !fit_mesh(raw, name, m, w, err)) {
        EXPECT_EQ(err.rfind(std::string(name) + ": ", 0), 0u) << err;
        stopped += err.find("did not finish") != std::string::npos || err.find("crashed") != std::string::npos;
        return;
    }
    expect_valid_mesh(m);
}

// Replace, insert or delete a few bytes, biased toward the characters these formats care about.
std::string mutate(std::string s, std::mt19937& rng) {
    const char interesting[] = "0123456789-+./ \n\rvfnte#\\\0\xFF\xC3solidfacetvertex";
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits && !s.empty(); ++e) {
        const std::size_t at = rng() % s.size();
        const char c = interesting[rng() % (sizeof interesting - 1)];
        switch (rng() % 3) {
        case 0: s[at] = c; break;
        case 1: s.insert(s.begin() + static_cast<std::ptrdiff_t>(at), c); break;
        default: s.erase(at, 1 + rng() % 16); break;
        }
    }
    return s;
}

TEST(SimRandomInputs, MutatedObjAndStl) {
    std::mt19937 rng(q3d_test::seed("SimRandomInputs.MutatedObjAndStl"));
    const std::string bunny(reinterpret_cast<const char*>(assets::bunny_obj), 4000);  // its first lines
    const std::string stl = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                            "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\n"
                            "vertex 0 1 0\nendloop\nendfacet\nendsolid s\n";
    std::string binary(84, '\0');
    binary[80] = 2;
    for (int i = 0; i < 100; ++i) binary.push_back(static_cast<char>(i * 37));
    const std::string obj_face = bunny + "\nf 1 2 3\nf -1 -2 -3 -4 -5\n";
    for (int i = 0; i < 400; ++i) {
        expect_valid_or_error(mutate(obj_face, rng), mesh_format::obj, "m.obj");
        expect_valid_or_error(mutate(stl, rng), mesh_format::stl, "m.stl");
        expect_valid_or_error(mutate(binary, rng), mesh_format::stl, "b.stl");
    }
}

TEST(SimRandomInputs, MutatedFilesThroughAssimp) {
    // A tetrahedron as OFF, ASCII PLY and COLLADA: mutated, each is a mesh or "NAME: reason".
    std::mt19937 rng(q3d_test::seed("SimRandomInputs.MutatedFilesThroughAssimp"));
    const std::string off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
    const std::string ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                            "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
    const std::string dae =
        "<?xml version=\"1.0\"?><COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">"
        "<library_geometries><geometry id=\"g\"><mesh><source id=\"p\"><float_array id=\"a\" count=\"12\">"
        "0 0 0 1 0 0 0 1 0 0 0 1</float_array><technique_common><accessor source=\"#a\" count=\"4\" stride=\"3\">"
        "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/>"
        "</accessor></technique_common></source><vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/>"
        "</vertices><triangles count=\"4\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/>"
        "<p>0 2 1 0 1 3 1 2 3 0 3 2</p></triangles></mesh></geometry></library_geometries><library_visual_scenes>"
        "<visual_scene id=\"s\"><node><instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes>"
        "<scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>";
    int stopped = 0;  // files assimp crashed or looped on: an error message, q3d-sim carries on
    for (int i = 0; i < 60; ++i) {
        expect_valid_or_error_via_assimp(mutate(off, rng), "m.off", stopped);
        expect_valid_or_error_via_assimp(mutate(ply, rng), "m.ply", stopped);
        expect_valid_or_error_via_assimp(mutate(dae, rng), "m.dae", stopped);
    }
    std::printf("assimp crashed or looped on %d of 180 mutated files\n", stopped);
}

TEST(SimRandomInputs, RandomBytes) {
    std::mt19937 rng(q3d_test::seed("SimRandomInputs.RandomBytes"));
    int unused = 0;
    for (int i = 0; i < 300; ++i) {
        std::string s(rng() % 600, '\0');
        for (char& c : s) c = static_cast<char>(rng());
        expect_valid_or_error(s, mesh_format::obj, "r.obj");
        expect_valid_or_error(s, mesh_format::stl, "r.stl");
        if (i < 60) expect_valid_or_error_via_assimp(s, "r.glb", unused);
    }
}

} // namespace
