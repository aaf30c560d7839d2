// tests/sim/test_stl.cpp - the STL loader: binary and ASCII detection (binary files starting with
// "solid" exist), welding, and every malformed form (truncated, absurd counts, text in numbers, empty,
// UTF-16, non-finite values).
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "mesh_io/load.hpp"
#include "mesh_io/stl.hpp"

namespace {

using namespace q3d::sim;

struct tri {
    float v[9];
};

void put_u32(std::string& s, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void put_f32(std::string& s, float f) {
    std::uint32_t u = 0;
    std::memcpy(&u, &f, 4);
    put_u32(s, u);
}

std::string binary_stl(const std::vector<tri>& tris, const std::string& header = "binary", std::uint32_t count_override = 0,
                       bool use_override = false) {
    std::string s = header;
    s.resize(80, ' ');
    put_u32(s, use_override ? count_override : static_cast<std::uint32_t>(tris.size()));
    for (const tri& t : tris) {
        for (int i = 0; i < 3; ++i) put_f32(s, 0.0f);  // facet normal (ignored)
        for (float f : t.v) put_f32(s, f);
        s.push_back(0);
        s.push_back(0);
    }
    return s;
}

// The 12 triangles of a unit cube, counter-clockwise from outside.
std::vector<tri> cube() {
    const float p[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                          {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {3, 0, 4}, {3, 4, 7}};
    std::vector<tri> out;
    for (const auto& t : f) {
        tri x{};
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) x.v[c * 3 + k] = p[t[c]][k];
        out.push_back(x);
    }
    return out;
}

struct parsed {
    bool ok = false;
    raw_mesh raw;
    std::vector<std::string> warnings;
    std::string err;
};

parsed parse(const std::string& data) {
    parsed p;
    p.ok = parse_stl(data, "t.stl", p.raw, p.warnings, p.err);
    return p;
}

std::string error_of(const std::string& data, const std::string& prefix) {
    const parsed p = parse(data);
    EXPECT_FALSE(p.ok);
    EXPECT_EQ(p.err.rfind(prefix, 0), 0u) << "expected prefix '" << prefix << "', got: " << p.err;
    return p.err;
}

const char* const ascii_triangle =
    "solid one\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
    "  endloop\n endfacet\nendsolid one\n";

TEST(SimStl, BinaryCubeIsWelded) {
    parsed p = parse(binary_stl(cube()));
    ASSERT_TRUE(p.ok) << p.err;
    EXPECT_EQ(p.raw.positions.size(), 8u);
    EXPECT_EQ(p.raw.triangles.size(), 36u);
}

TEST(SimStl, BinaryWhoseHeaderStartsWithSolid) {
    const std::string data = binary_stl(cube(), "solid cube exported by a CAD tool");
    EXPECT_TRUE(is_binary_stl(data));
    parsed p = parse(data);
    ASSERT_TRUE(p.ok) << p.err;
    EXPECT_EQ(p.raw.triangles.size(), 36u);
}

TEST(SimStl, MinusZeroWeldsWithZero) {
    std::vector<tri> t = {{{0, 0, 0, 1, 0, 0, 0, 1, 0}}, {{-0.0f, 0, 0, 0, 1, 0, -1, 0, 0}}};
    parsed p = parse(binary_stl(t));
    ASSERT_TRUE(p.ok) << p.err;
    EXPECT_EQ(p.raw.positions.size(), 4u);
}

TEST(SimStl, AsciiForms) {
    parsed one = parse(ascii_triangle);
    ASSERT_TRUE(one.ok) << one.err;
    EXPECT_EQ(one.raw.triangles.size(), 3u);
    // Two solids, CRLF, upper case, exponents, no names, no final newline.
    parsed two = parse("SOLID\r\nFACET NORMAL 0 0 1\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\nVERTEX 1.0e+00 0 0\r\n"
                       "VERTEX 0 1E0 0\r\nENDLOOP\r\nENDFACET\r\nENDSOLID\r\nsolid b\nfacet normal 0 0 0\nouter loop\n"
                       "vertex 0 0 0\nvertex 0 1 0\nvertex -1 0 0\nendloop\nendfacet\nendsolid b");
    ASSERT_TRUE(two.ok) << two.err;
    EXPECT_EQ(two.raw.triangles.size(), 6u);
    EXPECT_EQ(two.raw.positions.size(), 4u);  // welded across solids
    // A polygon facet (some exporters): fanned.
    parsed quad = parse("solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
                        "vertex 0 1 0\nendloop\nendfacet\nendsolid q\n");
    ASSERT_TRUE(quad.ok) << quad.err;
    EXPECT_EQ(quad.raw.triangles.size(), 6u);
}

TEST(SimStl, TrailingBytesAfterBinaryWarn) {
    std::string data = binary_stl(cube());
    data += "padding";
    parsed p = parse(data);
    ASSERT_TRUE(p.ok) << p.err;
    ASSERT_EQ(p.warnings.size(), 1u);
    EXPECT_NE(p.warnings[0].find("7 bytes after the last triangle"), std::string::npos);
}

TEST(SimStlErrors, TruncatedBinary) {
    std::string data = binary_stl(cube());
    data.resize(data.size() - 30);
    EXPECT_NE(error_of(data, "t.stl: ").find("truncated binary STL: the header says 12 triangles"), std::string::npos);
}

TEST(SimStlErrors, AbsurdCountIsRefusedBeforeAllocating) {
    std::string data = binary_stl({}, "binary", 0xFFFFFFFFu, true);
    data.resize(100, '\0');
    EXPECT_NE(error_of(data, "t.stl: ").find("the header says 4294967295 triangles"), std::string::npos);
}

TEST(SimStlErrors, ZeroTrianglesAndTooShort) {
    EXPECT_NE(error_of(binary_stl({}), "t.stl: ").find("no triangles"), std::string::npos);  // count 0, no data
    EXPECT_NE(error_of("garbage", "t.stl: ").find("too short"), std::string::npos);
}

TEST(SimStlErrors, NonFiniteCoordinates) {
    std::vector<tri> t = cube();
    t[3].v[4] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_NE(error_of(binary_stl(t), "t.stl: ").find("triangle 4"), std::string::npos);
    t = cube();
    t[0].v[0] = std::numeric_limits<float>::infinity();
    error_of(binary_stl(t), "t.stl: ");
}

TEST(SimStlErrors, TextInNumberFields) {
    std::string bad = ascii_triangle;
    bad.replace(bad.find("vertex 1 0 0"), 12, "vertex 1 abc 0");
    EXPECT_NE(error_of(bad, "t.stl:5: ").find("'abc' is not a number"), std::string::npos);
    std::string nan = ascii_triangle;
    nan.replace(nan.find("vertex 0 1 0"), 12, "vertex 0 nan 0");
    error_of(nan, "t.stl:6: ");
}

TEST(SimStlErrors, BrokenAsciiStructure) {
    error_of("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n", "t.stl:");
    error_of("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n",
             "t.stl:6: ");
    error_of("solid x\nbanana\nendsolid x\n", "t.stl:2: ");
    error_of("solid x\nendsolid x\n", "t.stl: ");
}

TEST(SimStlErrors, EmptyAndUtf16) {
    EXPECT_NE(error_of("", "t.stl: ").find("empty"), std::string::npos);
    EXPECT_NE(error_of(" \n\n", "t.stl: ").find("empty"), std::string::npos);
    std::string utf16 = "\xFF\xFE";
    for (char c : std::string(ascii_triangle)) {
        utf16.push_back(c);
        utf16.push_back('\0');
    }
    EXPECT_NE(error_of(utf16, "t.stl:1: ").find("UTF-16"), std::string::npos);
    // A Latin-1 solid name loads (tests/sim/test_loader_details.cpp).
}

TEST(SimStlLoad, FitsAndComputesNormals) {
    host_mesh m;
    std::vector<std::string> w;
    std::string err;
    ASSERT_TRUE(load_mesh_data(binary_stl(cube()), mesh_format::stl, "cube.stl", m, w, err)) << err;
    EXPECT_EQ(m.positions.size(), 24u);
    EXPECT_EQ(m.normals.size(), 24u);
    EXPECT_EQ(m.indices.size(), 36u);
    EXPECT_EQ(m.scale.raw(), 32768);  // half of the unit cube's size, in q16_16
    for (std::size_t v = 0; v < 8; ++v)  // smooth normals of a cube corner point outward along the diagonal
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(m.normals[v * 3 + std::size_t(k)] > 0, m.positions[v * 3 + std::size_t(k)] > 0);
}

} // namespace
