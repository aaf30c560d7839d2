// tests/sim/test_loader_details.cpp - regression tests for the loaders' details (Latin-1 names, CR-only
// line ends, STL edge cases, reserved names, scale warnings) and for overflowing OBJ normals: each
// failed before its fix.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "mesh_io/load.hpp"
#include "mesh_io/meshc.hpp"

namespace {

using namespace q3d::sim;

struct loaded {
    bool ok = false;
    host_mesh mesh;
    std::vector<std::string> warnings;
    std::string err;
};

loaded load(const std::string& data, mesh_format f, const char* name) {
    loaded l;
    l.ok = load_mesh_data(data, f, name, l.mesh, l.warnings, l.err);
    return l;
}

bool any_warning_has(const loaded& l, const char* text) {
    for (const std::string& w : l.warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

const char* const triangle_obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(SimLoaderDetails, LatinOneNamesAndCommentsLoad) {
    const std::string obj = std::string("# Gr\xF6\xDF" "e\n") + "o Teil\xE4\nusemtl caf\xE9\ng Fl\xE4" "che\n" +
                            triangle_obj + "f 1 2 3\n";
    const loaded l = load(obj, mesh_format::obj, "latin1.obj");
    ASSERT_TRUE(l.ok) << l.err;
    EXPECT_EQ(l.mesh.indices.size(), 3u);
    const std::string stl = "solid Teil\xE4\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                            "   vertex 0 1 0\n  endloop\n endfacet\nendsolid Teil\xE4\n";
    const loaded s = load(stl, mesh_format::stl, "latin1.stl");
    EXPECT_TRUE(s.ok) << s.err;
}

TEST(SimLoaderDetails, NumbersStayStrictAndUtf16IsStillRefused) {
    loaded l = load(std::string("v 0 0 0\nv 1\xE9 0 0\nv 0 1 0\nf 1 2 3\n"), mesh_format::obj, "n.obj");
    EXPECT_FALSE(l.ok);
    EXPECT_EQ(l.err.rfind("n.obj:2: ", 0), 0u) << l.err;
    l = load(std::string("\xFF\xFEv\0 \0", 6), mesh_format::obj, "u.obj");
    EXPECT_FALSE(l.ok);
    EXPECT_NE(l.err.find("UTF-16"), std::string::npos) << l.err;
}

TEST(SimLoaderDetails, CarriageReturnOnlyLineEnds) {
    const loaded l = load("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r", mesh_format::obj, "mac.obj");
    ASSERT_TRUE(l.ok) << l.err;
    EXPECT_EQ(l.mesh.indices.size(), 3u);
}

std::string binary_triangle_stl(std::uint32_t header_count) {
    std::string s = "streamed";
    s.resize(80, ' ');
    auto u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    };
    auto f32 = [&](float f) {
        std::uint32_t u = 0;
        std::memcpy(&u, &f, 4);
        u32(u);
    };
    u32(header_count);
    for (float f : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) f32(f);
    s.push_back(0);
    s.push_back(0);
    return s;
}

TEST(SimLoaderDetails, BinaryStlWithCountZeroLoadsWithAWarning) {
    const loaded l = load(binary_triangle_stl(0), mesh_format::stl, "stream.stl");
    ASSERT_TRUE(l.ok) << l.err;
    EXPECT_EQ(l.mesh.indices.size(), 3u);
    EXPECT_TRUE(any_warning_has(l, "count is 0 but the file holds 1 triangles"));
}

TEST(SimLoaderDetails, AsciiStlWithTrailingNulIsText) {
    std::string stl = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                      "   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n";
    stl.push_back('\0');
    const loaded l = load(stl, mesh_format::stl, "nul.stl");
    ASSERT_TRUE(l.ok) << l.err;
    EXPECT_EQ(l.mesh.indices.size(), 3u);
}

TEST(SimLoaderDetails, DoubleUnderscoreNamesAreReserved) {
    EXPECT_FALSE(is_valid_mesh_name("a__b"));
    EXPECT_FALSE(is_valid_mesh_name("mesh__"));
    EXPECT_TRUE(is_valid_mesh_name("a_b"));
}

TEST(SimLoaderDetails, SaturatedScaleWarningIsShort) {
    const loaded l = load("v 0 0 0\nv 1e300 0 0\nv 0 1e300 0\nf 1 2 3\n", mesh_format::obj, "huge.obj");
    ASSERT_TRUE(l.ok) << l.err;
    EXPECT_NE(l.mesh.scale_note.find("saturates"), std::string::npos) << l.mesh.scale_note;
    EXPECT_LT(l.mesh.scale_note.size(), 200u) << l.mesh.scale_note;
    for (const std::string& w : l.warnings) EXPECT_LT(w.size(), 200u) << w;
}

TEST(SimLoaderDetails, HugeObjNormalsAreNormalisedNotZeroed) {
    const std::string obj = std::string(triangle_obj) + "vn 0 0 2e154\nvn 0 0 1e300\nvn 0 3e200 3e200\n" +
                            "f 1//1 2//2 3//3\n";
    const loaded l = load(obj, mesh_format::obj, "normals.obj");
    ASSERT_TRUE(l.ok) << l.err;
    ASSERT_EQ(l.mesh.normals.size(), 9u);
    for (std::size_t v = 0; v < 3; ++v) {  // unit length each, none the (0, 0, 0) of an infinite length
        const double x = l.mesh.normals[3 * v], y = l.mesh.normals[3 * v + 1], z = l.mesh.normals[3 * v + 2];
        EXPECT_NEAR(std::sqrt(x * x + y * y + z * z), 16384.0, 2.0) << "vertex " << v;
    }
}

} // namespace
