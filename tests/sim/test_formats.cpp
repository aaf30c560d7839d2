// tests/sim/test_formats.cpp - mesh files through assimp: every format renders or is refused with the
// file's name and assimp's reason; node transforms, the first-mesh choice, creases, welding.
//
// The files are made here: small text files (PLY, OFF, COLLADA, glTF with an embedded buffer), a
// binary .glb written by glb_file(), and FBX / 3DS / binary PLY written by assimp's exporter from the
// OFF cube (what a modeller's export gives).
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "mesh_io/assimp_read.hpp"
#include "mesh_io/closed.hpp"
#include "mesh_io/load.hpp"
#include "render/blank.hpp"
#include "render/render.hpp"

namespace {

using namespace q3d::sim;

const std::string dir = Q3D_FORMATS_SCRATCH;

std::string write_file(const std::string& name, const std::string& data) {
    const std::string path = dir + "/" + name;
    std::ofstream(path, std::ios::binary) << data;
    return path;
}

const char* const cube_off =
    "OFF\n8 6 0\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

const char* const quad_ply =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 255 255 255\n4 0 1 2 3\n";

const char* const triangle_dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri"><mesh>
      <source id="tri-pos"><float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 1 0</float_array>
        <technique_common><accessor source="#tri-pos-array" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="a"><instance_geometry url="#tri"/></node>
    <node id="b"><translate>3 0 0</translate><instance_geometry url="#tri"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";

// The cube's 8 corners and 12 triangles (counter-clockwise seen from outside) as glTF buffers.
std::string cube_buffer() {
    const float p[24] = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1};
    const std::uint16_t t[36] = {0, 3, 2, 0, 2, 1, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
    std::string b(reinterpret_cast<const char*>(p), sizeof p);
    b.append(reinterpret_cast<const char*>(t), sizeof t);
    return b;  // 96 + 72 = 168 bytes
}

std::string base64(const std::string& s) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string r;
    for (std::size_t i = 0; i < s.size(); i += 3) {
        std::uint32_t v = std::uint32_t(std::uint8_t(s[i])) << 16;
        if (i + 1 < s.size()) v |= std::uint32_t(std::uint8_t(s[i + 1])) << 8;
        if (i + 2 < s.size()) v |= std::uint8_t(s[i + 2]);
        r += k[v >> 18 & 63];
        r += k[v >> 12 & 63];
        r += i + 1 < s.size() ? k[v >> 6 & 63] : '=';
        r += i + 2 < s.size() ? k[v & 63] : '=';
    }
    return r;
}

// glTF JSON for the cube: two nodes using the mesh, the second moved by +3 in x and, when `mirror`,
// scaled by -1 in x (a mirroring transform). `uri` names the buffer (empty: the .glb's BIN chunk).
std::string cube_gltf(const std::string& uri, bool mirror) {
    return std::string(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],)") +
           R"("nodes":[{"mesh":0},{"mesh":0,"translation":[3,0,0])" + (mirror ? R"(,"scale":[-1,1,1])" : "") + "}]," +
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)" +
           R"("buffers":[{"byteLength":168)" + (uri.empty() ? "" : R"(,"uri":")" + uri + "\"") + "}]," +
           R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},{"buffer":0,"byteOffset":96,"byteLength":72}],)" +
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3","min":[-1,-1,-1],"max":[1,1,1]},)" +
           R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
}

void put_u32(std::string& s, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s += char(v >> (8 * i) & 0xFF);
}

// A binary glTF: the 12-byte header, a JSON chunk and a BIN chunk, each padded to 4 bytes.
std::string glb_file() {
    std::string json = cube_gltf("", false), bin = cube_buffer();
    while (json.size() % 4) json += ' ';
    while (bin.size() % 4) bin += '\0';
    std::string g = "glTF";
    put_u32(g, 2);
    put_u32(g, std::uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put_u32(g, std::uint32_t(json.size()));
    g += "JSON" + json;
    put_u32(g, std::uint32_t(bin.size()));
    g += std::string("BIN\0", 4) + bin;
    return g;
}

// The OFF cube exported by assimp in `format` (an assimp exporter id) to `name`.
std::string exported_cube(const char* format, const std::string& name) {
    const std::string off = write_file("export-source.off", cube_off);
    Assimp::Importer imp;
    const aiScene* s = imp.ReadFile(off, 0);
    EXPECT_NE(s, nullptr) << imp.GetErrorString();
    const std::string path = dir + "/" + name;
    Assimp::Exporter ex;
    EXPECT_EQ(s ? ex.Export(s, format, path) : AI_FAILURE, AI_SUCCESS) << format << ": " << ex.GetErrorString();
    return path;
}

struct loaded {
    bool ok = false;
    host_mesh mesh;
    std::vector<std::string> warnings;
    std::string err;
};

loaded load(const std::string& path, mesh_load_options o = {}) {
    loaded l;
    l.ok = load_mesh(path, o, l.mesh, l.warnings, l.err);
    return l;
}

std::size_t pixels_of(const host_mesh& m) {
    render_options o;
    o.camera.framed = true;
    o.camera.yaw = default_mesh_yaw;
    o.camera.pitch = default_mesh_pitch;
    o.cull_back = is_closed(m);
    o.two_sided = !o.cull_back;
    image_rgb img;
    std::string err;
    EXPECT_TRUE(render(m, o, img, err)) << err;
    return drawn_pixels(img);
}

TEST(SimFormats, EveryFormatRendersNonBlank) {
    write_file("cube.bin", cube_buffer());
    const std::vector<std::string> files = {
        write_file("quad.ply", quad_ply),
        write_file("cube.off", cube_off),
        write_file("tri.dae", triangle_dae),
        write_file("cube.gltf", cube_gltf("data:application/octet-stream;base64," + base64(cube_buffer()), false)),
        write_file("cube.glb", glb_file()),
        write_file("cube-external.gltf", cube_gltf("cube.bin", false)),  // its buffer in cube.bin beside it
        exported_cube("fbxa", "cube-ascii.fbx"),
        exported_cube("3ds", "cube.3ds"),
        exported_cube("plyb", "cube-binary.ply"),
        exported_cube("collada", "cube.dae"),
        exported_cube("glb2", "cube-exported.glb"),
    };
    for (const std::string& f : files) {
        const loaded l = load(f);
        ASSERT_TRUE(l.ok) << f << ": " << l.err;
        EXPECT_GE(l.mesh.indices.size() / 3, 1u) << f;
        EXPECT_GT(pixels_of(l.mesh), 240u * 240u / 100) << f;  // more than the 1 % that warns
    }
}

TEST(SimFormats, BinaryFbxLoadsOrIsRefusedWithTheReason) {
    // Assimp 5.2's importer refuses the binary FBX its own exporter writes ("FBX-Tokenize ... block
    // offset is out of range"): whichever way a version goes, a picture or the file's name and reason.
    const std::string f = exported_cube("fbx", "cube.fbx");
    const loaded l = load(f);
    if (l.ok) EXPECT_GT(pixels_of(l.mesh), 240u * 240u / 100);
    else EXPECT_EQ(l.err.rfind(f + ": assimp cannot read it: ", 0), 0u) << l.err;
}

TEST(SimFormats, TheOffCubeIsWeldedClosedAndFaceted) {
    const loaded smooth = load(write_file("cube.off", cube_off));
    ASSERT_TRUE(smooth.ok) << smooth.err;
    EXPECT_EQ(smooth.mesh.positions.size() / 3, 8u);  // quads triangulated, corners shared
    EXPECT_EQ(smooth.mesh.indices.size() / 3, 12u);
    EXPECT_TRUE(is_closed(smooth.mesh));
    mesh_load_options o;
    o.crease_degrees = 30;
    const loaded creased = load(write_file("cube.off", cube_off), o);
    ASSERT_TRUE(creased.ok) << creased.err;
    EXPECT_EQ(creased.mesh.positions.size() / 3, 24u);  // a vertex per face at each corner
    for (std::size_t v = 0; v < 24; ++v) {  // each normal is a face's: one axis, unit length
        const std::int16_t* n = &creased.mesh.normals[v * 3];
        EXPECT_EQ(std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]), 16384) << v;
    }
}

TEST(SimFormats, PlyColoursAreKept) {
    const loaded l = load(write_file("quad.ply", quad_ply));
    ASSERT_TRUE(l.ok) << l.err;
    ASSERT_EQ(l.mesh.colors.size(), 12u);
    EXPECT_EQ(l.mesh.indices.size() / 3, 2u);
}

TEST(SimFormats, AllMeshesWithNodeTransformsOrTheFirst) {
    const std::string dae = write_file("tri.dae", triangle_dae);
    const loaded all = load(dae);
    ASSERT_TRUE(all.ok) << all.err;
    EXPECT_EQ(all.mesh.indices.size() / 3, 2u);
    EXPECT_EQ(all.mesh.positions.size() / 3, 6u);  // the second moved by its node: no shared corner
    mesh_load_options first;
    first.meshes = mesh_selection::first;
    const loaded one = load(dae, first);
    ASSERT_TRUE(one.ok) << one.err;
    EXPECT_EQ(one.mesh.indices.size() / 3, 1u);
    const loaded cubes = load(write_file("two.gltf", cube_gltf("data:application/octet-stream;base64," +
                                                                   base64(cube_buffer()), false)));
    ASSERT_TRUE(cubes.ok) << cubes.err;
    EXPECT_EQ(cubes.mesh.indices.size() / 3, 24u);
    EXPECT_TRUE(is_closed(cubes.mesh));
}

TEST(SimFormats, AMirroringNodeKeepsTheWindingOutward) {
    const loaded l = load(write_file("mirror.gltf", cube_gltf("data:application/octet-stream;base64," +
                                                                  base64(cube_buffer()), true)));
    ASSERT_TRUE(l.ok) << l.err;
    ASSERT_TRUE(is_closed(l.mesh));
    // Every face's normal points away from its cube's centre (x < 0 for the first, x > 0 the mirrored).
    const auto& p = l.mesh.positions;
    for (std::size_t t = 0; t < l.mesh.indices.size(); t += 3) {
        const std::int16_t* a = &p[l.mesh.indices[t] * 3u];
        const std::int16_t* b = &p[l.mesh.indices[t + 1] * 3u];
        const std::int16_t* c = &p[l.mesh.indices[t + 2] * 3u];
        const double cx = (a[0] + b[0] + c[0]) / 3.0 < 0 ? -9830.4 : 9830.4;  // centres at -0.6 and +0.6
        const double u[3] = {double(b[0] - a[0]), double(b[1] - a[1]), double(b[2] - a[2])};
        const double v[3] = {double(c[0] - a[0]), double(c[1] - a[1]), double(c[2] - a[2])};
        const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        const double out[3] = {(a[0] + b[0] + c[0]) / 3.0 - cx, (a[1] + b[1] + c[1]) / 3.0, (a[2] + b[2] + c[2]) / 3.0};
        EXPECT_GT(n[0] * out[0] + n[1] * out[1] + n[2] * out[2], 0) << t / 3;
    }
}

TEST(SimFormats, RefusedFilesNameTheFileAndAssimpsReason) {
    for (const auto& [name, data] : {std::pair<std::string, std::string>{"broken.dae", "<COLLADA><library"},
                                     {"broken.gltf", "{\"asset\":"},
                                     {"broken.glb", std::string("glTF\2\0\0\0\xFF\0\0\0", 12)},
                                     {"noise.fbx", "this is not an FBX file"},
                                     {"noise.xyz123", "nothing any reader knows"}}) {
        const std::string path = write_file(name, data);
        const loaded l = load(path);
        EXPECT_FALSE(l.ok) << name;
        EXPECT_EQ(l.err.rfind(path + ": ", 0), 0u) << l.err;
        EXPECT_NE(l.err.find("assimp cannot read it: "), std::string::npos) << l.err;
        EXPECT_GT(l.err.size(), path.size() + 30) << l.err;  // a reason follows
    }
    const loaded missing = load(dir + "/missing.glb");
    EXPECT_FALSE(missing.ok);
    EXPECT_EQ(missing.err.rfind(dir + "/missing.glb: ", 0), 0u) << missing.err;
}

TEST(SimFormats, GeometryWithoutTrianglesIsRefused) {
    const std::string ply = write_file(
        "points.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "end_header\n0 0 0\n1 0 0\n0 1 0\n");
    const loaded l = load(ply);
    EXPECT_FALSE(l.ok);
    EXPECT_EQ(l.err.rfind(ply + ": ", 0), 0u) << l.err;
}

TEST(SimFormats, ObjAndStlCanGoThroughAssimpToo) {
    mesh_load_options o;
    o.loader = mesh_loader::assimp;
    const std::string obj = write_file("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const loaded l = load(obj, o);
    ASSERT_TRUE(l.ok) << l.err;
    EXPECT_EQ(l.mesh.indices.size(), 3u);
    // The built-in parser keeps its line-numbered messages.
    const std::string bad = write_file("bad.obj", "v 0 0 0\nv 1 x 0\nf 1 2 3\n");
    const loaded builtin = load(bad);
    EXPECT_FALSE(builtin.ok);
    EXPECT_EQ(builtin.err.rfind(bad + ":2: ", 0), 0u) << builtin.err;
}

TEST(SimFormats, FromMemoryTheNameIsTheHint) {
    host_mesh m;
    std::vector<std::string> w;
    std::string err;
    ASSERT_TRUE(load_mesh_data(cube_off, mesh_format::unknown, "cube.off", m, w, err)) << err;
    EXPECT_EQ(m.indices.size() / 3, 12u);
    ASSERT_TRUE(load_mesh_data(glb_file(), mesh_format::unknown, "cube.glb", m, w, err)) << err;
    EXPECT_EQ(m.indices.size() / 3, 24u);
    EXPECT_FALSE(load_mesh_data("", mesh_format::assimp, "empty.ply", m, w, err));
    EXPECT_EQ(err, "empty.ply: the file is empty");
}

} // namespace

namespace {

// Broken OBJ and STL files (each a case the built-in parsers' tests refuse) through both loaders.
std::vector<std::string> broken_obj_and_stl() {
    const std::string sq = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
    std::vector<std::string> c = {
        sq + "f 1 2 5\n", sq + "f 0 1 2\n", sq + "f -5 1 2\n", sq + "f 1/2 2/2 3/2\n", sq + "f 1//1 2//1 3//1\n",
        sq + "f 1 2 x\n", sq + "f 1 2 99999999999999999999999\n", sq + "f 1// 2// 3//\n",
        sq + "v 1.0 abc 2\nf 1 2 3\n", sq + "v 1.0 2.0\nf 1 2 3\n", sq + "v 1,5 2 3\nf 1 2 3\n",
        sq + "v nan 0 0\nf 5 2 3\n", sq + "v inf 0 0\nf 5 2 3\n", sq + "v 1e999 0 0\nf 5 2 3\n",
        sq + "v 1 2 3 oops\nf 1 2 3\n", sq + "vn 0 0 one\nf 1 2 3\n", sq + "vt u v\nf 1 2 3\n",
        "v 0 0 0\r\nv 1 0 0\r\n\r\nv 0 x 0\r\nf 1 2 3\r\n", std::string("\xFF\xFEv\0 \0", 6),
        std::string("v\0 \0" "0\0", 6), "v 0 0 0\nv 0 \xC0\xAF 0\nv 1 0 0\nf 1 2 3\n"};
    return c;
}

const char* const broken_stl[] = {
    "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 x 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n",
    "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid s\n",
    "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n",
};

} // namespace

TEST(SimFormats, TheBuiltInParsersRefuseWhatAssimpAccepts) {
    // Why OBJ and STL keep their parsers: every broken file is refused with its line, while assimp 5.2
    // reads some as a mesh (measured by this test: 7 of the 21 OBJ and 1 of the 3 STL files accepted),
    // and its refusals carry no line. The count is printed; the test asks only that the built-in
    // parsers refuse them all.
    mesh_load_options via_assimp;
    via_assimp.loader = mesh_loader::assimp;
    int assimp_accepts = 0;
    for (const std::string& text : broken_obj_and_stl()) {
        host_mesh m;
        std::vector<std::string> w;
        std::string err, assimp_err;
        EXPECT_FALSE(load_mesh_data(text, mesh_format::obj, "t.obj", m, w, err)) << text;
        EXPECT_EQ(err.rfind("t.obj:", 0), 0u) << err;
        EXPECT_TRUE(err.size() > 6 && err[6] >= '1' && err[6] <= '9') << "no line number: " << err;
        assimp_accepts += load_mesh_data(text, mesh_format::obj, "t.obj", via_assimp, m, w, assimp_err);
    }
    for (const char* text : broken_stl) {
        host_mesh m;
        std::vector<std::string> w;
        std::string err, assimp_err;
        EXPECT_FALSE(load_mesh_data(text, mesh_format::stl, "t.stl", m, w, err)) << text;
        EXPECT_EQ(err.rfind("t.stl:", 0), 0u) << err;
        assimp_accepts += load_mesh_data(text, mesh_format::stl, "t.stl", via_assimp, m, w, assimp_err);
    }
    std::printf("assimp accepts %d of %zu broken OBJ/STL files the built-in parsers refuse\n", assimp_accepts,
                broken_obj_and_stl().size() + std::size(broken_stl));
}

TEST(SimFormats, AFileAssimpCrashesOrLoopsOnIsAnErrorNotACrash) {
    // Assimp 5.2 dereferences a missing float_array count and loops on a broken PLY header; it runs in a
    // child process (mesh_io/isolated.hpp), so these are messages.
    std::string no_count = triangle_dae;
    no_count.replace(no_count.find(" count=\"9\""), 10, "");
    raw_mesh raw;
    std::vector<std::string> w;
    std::string err;
    EXPECT_FALSE(parse_with_assimp(no_count, "nocount.dae", mesh_selection::all, raw, w, err));
    EXPECT_EQ(err.rfind("nocount.dae: the parser crashed on it (", 0), 0u) << err;  // a signal, or ASan's exit
    const std::string looping = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                "property float z\nelementty lis\n uchar ex_indices\nend_header1 0 0\n0 1\n3 0 2 1\n";
    EXPECT_FALSE(parse_with_assimp(looping, "loop.ply", mesh_selection::all, raw, w, err, 1.0));
    EXPECT_EQ(err, "loop.ply: the parser did not finish within 1 s (a malformed file it loops on)");
    // A good file comes back whole through the pipe.
    ASSERT_TRUE(parse_with_assimp(triangle_dae, "tri.dae", mesh_selection::all, raw, w, err)) << err;
    EXPECT_EQ(raw.triangles.size(), 6u);
    EXPECT_EQ(raw.positions.size(), 6u);
}
