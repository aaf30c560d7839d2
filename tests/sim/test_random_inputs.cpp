// tests/sim/test_random_inputs.cpp - a seeded sweep of mutated and random files through both loaders
// (the libFuzzer targets explore further in CI): every input gives a valid mesh or a located error.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "mesh_io/load.hpp"
#include "q3d_seed.hpp"
#include "scenes/assets.hpp"

namespace {

using namespace q3d::sim;

void expect_valid_or_error(const std::string& data, mesh_format f, const char* name) {
    host_mesh m;
    std::vector<std::string> w;
    std::string err;
    if (!load_mesh_data(data, f, name, m, w, err)) {
        EXPECT_EQ(err.rfind(name, 0), 0u) << err;  // "NAME:LINE: reason" or "NAME: reason"
        return;
    }
    const std::size_t v = m.positions.size() / 3;
    ASSERT_GT(v, 0u);
    ASSERT_LE(v, 65536u);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (std::uint16_t i : m.indices) ASSERT_LT(i, v);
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

TEST(SimRandomInputs, RandomBytes) {
    std::mt19937 rng(q3d_test::seed("SimRandomInputs.RandomBytes"));
    for (int i = 0; i < 300; ++i) {
        std::string s(rng() % 600, '\0');
        for (char& c : s) c = static_cast<char>(rng());
        expect_valid_or_error(s, mesh_format::obj, "r.obj");
        expect_valid_or_error(s, mesh_format::stl, "r.stl");
    }
}

} // namespace
