// tests/sim/test_cli.cpp - q3d-sim as a user runs it: exit codes (0 ok, 1 failure, 2 usage), messages
// "q3d-sim: FILE:LINE: reason", --help everywhere, files written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace {

struct result {
    int code = -1;
    std::string out, err;
};

std::string scratch() { return Q3D_SIM_SCRATCH; }

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_file(const std::string& path, const std::string& data) {
    std::ofstream out(path, std::ios::binary);
    out << data;
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

// Run q3d-sim with `args` (shell words) in the scratch folder.
result run(const std::string& args) {
    std::system(("mkdir -p '" + scratch() + "'").c_str());
    // Per process: CTest runs these tests in parallel in the same scratch folder.
    const std::string tag = std::to_string(getpid());
    const std::string out = scratch() + "/stdout-" + tag + ".txt", err = scratch() + "/stderr-" + tag + ".txt";
    const std::string cmd = "cd '" + scratch() + "' && '" + Q3D_SIM_EXE + "' " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
    const int status = std::system(cmd.c_str());
    result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

bool render_available() {
    static const bool available =
        run("render --scene cube --size 16x16 -o probe-" + std::to_string(getpid()) + ".png").code == 0;
    return available;
}

TEST(SimCli, HelpOnEveryCommand) {
    for (const char* cmd : {"--help", "-h", "help", "render --help", "diff --help", "animate --help", "meshc --help",
                            "--help-demo", "render -h"}) {
        const result r = run(cmd);
        EXPECT_EQ(r.code, 0) << cmd << "\n" << r.err;
        EXPECT_NE(r.out.find("usage: q3d-sim"), std::string::npos) << cmd;
        EXPECT_TRUE(r.err.empty()) << cmd << ": " << r.err;
    }
    const result render_help = run("render --help");
    for (const char* opt : {"--scene", "--mesh", "--shading", "--k", "--budget", "--size", "--format", "--band", "--cull",
                            "--view", "--seed", "--reference", "-o", "--quiet", "teapot|sphere|torus|cube|bunny|fan"})
        EXPECT_NE(render_help.out.find(opt), std::string::npos) << opt;
}

TEST(SimCli, UsageErrorsExitTwoNamingTheOption) {
    const std::pair<const char*, const char*> cases[] = {
        {"frobnicate", "unknown command 'frobnicate'"},
        {"render --bogus", "unknown option '--bogus'"},
        {"render --scene moon", "--scene: expected one of teapot, sphere"},
        {"render --shading toon", "--shading"},
        {"render --k 12", "--k: expected an integer in 0..8"},
        {"render --budget -1", "--budget"},
        {"render --size 240", "--size: expected WxH"},
        {"render --format rgb444", "--format"},
        {"render --band x", "--band"},
        {"render --cull front", "--cull"},
        {"render --view wireframe", "--view"},
        {"render --seed banana", "--seed"},
        {"render --fill-lights 3", "--fill-lights: expected an integer in 0..2"},
        {"tradeoff --fill-lights 3", "--fill-lights: expected an integer in 0..2"},
        {"render -o", "-o needs a value"},
        {"render --scene cube --mesh x.obj", "--scene and --mesh exclude each other"},
        {"diff only-one.png", "missing B.png"},
        {"diff a.png b.png c.png", "unexpected argument 'c.png'"},
        {"animate --frames 0", "--frames"},
        {"meshc --scene cube -o x.hpp", "--name is required"},
        {"meshc --scene cube --name 3d -o x.hpp", "not a usable C++ identifier"},
        {"meshc --name m -o x.hpp", "give exactly one of FILE and --scene"},
        {"meshc --scene cube --name m", "-o/--output is required"},
        {"--bogus", "unknown option '--bogus'"},
    };
    for (const auto& [args, message] : cases) {
        const result r = run(args);
        EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
        EXPECT_EQ(r.err.rfind("q3d-sim: ", 0), 0u) << args << ": " << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    }
}

TEST(SimCli, BrokenMeshFilesFailWithFileAndLine) {
    write_file(scratch() + "/broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
    write_file(scratch() + "/text.obj", "v 0 zero 0\n");
    write_file(scratch() + "/empty.stl", "");
    std::string truncated(84 + 50, '\0');
    truncated[80] = 10;  // claims 10 triangles, holds 1
    write_file(scratch() + "/truncated.stl", truncated);
    const std::pair<const char*, const char*> cases[] = {
        {"render --mesh broken.obj", "q3d-sim: broken.obj:3: f: vertex index 9 out of range"},
        {"render --mesh text.obj", "q3d-sim: text.obj:1: v: 'zero' is not a number"},
        {"render --mesh empty.stl", "q3d-sim: empty.stl: the file is empty"},
        {"render --mesh truncated.stl", "q3d-sim: truncated.stl: truncated binary STL"},
        {"render --mesh missing.obj", "q3d-sim: missing.obj: cannot open"},
        {"meshc broken.obj --name b -o b.hpp", "q3d-sim: broken.obj:3: "},
    };
    for (const auto& [args, message] : cases) {
        const result r = run(args);
        EXPECT_EQ(r.code, 1) << args;
        EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    }
}

TEST(SimCli, MeshcWritesAHeaderAndReportsItsSize) {
    const result r = run("meshc --scene cube --name cube_mesh -o cube_mesh.hpp");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("24 vertices, 12 triangles, 360 bytes of flash"), std::string::npos) << r.out;
    const std::string h = slurp(scratch() + "/cube_mesh.hpp");
    EXPECT_NE(h.find("inline constexpr q3d::mesh cube_mesh = {"), std::string::npos);
    const result quiet = run("meshc --scene cube --name cube_mesh -o cube_mesh.hpp --quiet");
    EXPECT_EQ(quiet.code, 0);
    EXPECT_TRUE(quiet.out.empty()) << quiet.out;
    const result unwritable = run("meshc --scene cube --name c -o /nonexistent-dir/c.hpp");
    EXPECT_EQ(unwritable.code, 1);
    EXPECT_NE(unwritable.err.find("q3d-sim: cannot write /nonexistent-dir/c.hpp"), std::string::npos);
}

TEST(SimCli, MeshFileWarningsAreShown) {
    std::string text;
    text += "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0.5 0.5 0\nv 0.50000001 0.5 0\nv 0.5 0.50000001 0\nf 1 2 3\nf 4 5 6\n";
    write_file(scratch() + "/sliver.obj", text);
    const result r = run("meshc sliver.obj --name s -o s.hpp --quiet");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("q3d-sim: warning: sliver.obj: "), std::string::npos) << r.err;
}

TEST(SimCli, DiffReportsMetricsAndWritesAHeatmap) {
    q3d::sim::image_rgb a(8, 8, {10, 20, 30}), b = a;
    b.at(1, 1) = {13, 20, 30};
    std::string err;
    ASSERT_TRUE(write_png(scratch() + "/a.png", a, err)) << err;
    ASSERT_TRUE(write_png(scratch() + "/b.png", b, err)) << err;
    const result r = run("diff a.png b.png --heatmap heat.png");
    EXPECT_EQ(r.code, 0) << r.err;
    for (const char* s : {"PSNR: ", "red        3  0.0469", "green      0  0.0000", "pixels off by more than 1 LSB: 1.562 %"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
    q3d::sim::image_rgb heat;
    ASSERT_TRUE(read_png(scratch() + "/heat.png", heat, err)) << err;
    EXPECT_EQ(heat.at(1, 1), (q3d::rgb8{0, 200, 0}));
    EXPECT_EQ(heat.at(0, 0), (q3d::rgb8{0, 0, 0}));
    const result same = run("diff a.png a.png");
    EXPECT_EQ(same.code, 0);
    EXPECT_NE(same.out.find("PSNR: inf (identical)"), std::string::npos);
    ASSERT_TRUE(write_png(scratch() + "/small.png", q3d::sim::image_rgb(4, 4), err));
    const result mismatch = run("diff a.png small.png");
    EXPECT_EQ(mismatch.code, 1);
    EXPECT_NE(mismatch.err.find("differ in size"), std::string::npos);
    const result missing = run("diff a.png nothere.png");
    EXPECT_EQ(missing.code, 1);
    EXPECT_NE(missing.err.find("q3d-sim: nothere.png"), std::string::npos) << missing.err;
}

TEST(SimCli, RenderWritesPngs) {
    ASSERT_TRUE(render_available()) << "q3d-sim render fails on the cube";
    std::remove((scratch() + "/teapot.png").c_str());
    const result r = run("render --size 64x48");
    EXPECT_EQ(r.code, 0) << r.err;
    q3d::sim::image_rgb img;
    std::string err;
    ASSERT_TRUE(read_png(scratch() + "/teapot.png", img, err)) << err;
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 48);
    const result q = run("render --scene torus --format gray8 --shading phong -o torus.png --quiet");
    EXPECT_EQ(q.code, 0) << q.err;
    EXPECT_TRUE(q.out.empty());
    EXPECT_TRUE(exists(scratch() + "/torus.png"));
    // Three directional lights, no point light: the adaptive kernel's 3x3 diffuse form.
    const result f = run("render --scene sphere --size 64x64 --fill-lights 2 --no-point-light -o fill.png --quiet");
    EXPECT_EQ(f.code, 0) << f.err;
    EXPECT_TRUE(exists(scratch() + "/fill.png"));
}

// tradeoff with one directional light and no point light, and with fill lights: its
// csv keeps its header, one row per mode, and the lights change the scene (phong's error differs).
TEST(SimCli, TradeoffTakesTheLights) {
    std::vector<std::string> phong_rows;
    int dir = 0;
    for (const char* lights : {"", "--no-point-light", "--no-point-light --fill-lights 2", "--fill-lights 1"}) {
        const std::string out = "trade" + std::to_string(dir++);
        const result r = run("tradeoff --scenes sphere --frames 1 -q --out-dir " + out + " " + lights);
        ASSERT_EQ(r.code, 0) << lights << ": " << r.err;
        std::ifstream csv(scratch() + "/" + out + "/tradeoff.csv");
        std::string header, line;
        ASSERT_TRUE(std::getline(csv, header)) << lights;
        EXPECT_EQ(header, "scene,mode,k,budget_lsb,ms_per_frame,psnr_db,max_err_lsb,mean_err_lsb,pct_pixels_over_1lsb");
        int rows = 0;
        std::string phong;  // phong's psnr_db and mean_err_lsb (the fields after its time)
        while (std::getline(csv, line)) {
            rows += line.rfind("sphere,", 0) == 0;
            if (line.rfind("sphere,phong,", 0) != 0) continue;
            std::vector<std::string> f;
            std::stringstream fields(line);
            for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
            ASSERT_EQ(f.size(), 9u) << line;
            phong = f[5] + "," + f[7];
        }
        // flat, gouraud, phong, combined k=1..6, adaptive at 5 budgets; rows_combined k=1..6 without the
        // point light (the rows pass stores no positions)
        EXPECT_EQ(rows, std::string(lights).find("--no-point-light") != std::string::npos ? 20 : 14) << lights;
        phong_rows.push_back(phong);
    }
    for (std::size_t i = 1; i < phong_rows.size(); ++i)
        EXPECT_NE(phong_rows[i], phong_rows[0]) << "lights case " << i << " left the scene as it was";
}

// tradeoff --size: the trade at another size (the csv says the same scenes, the images are that size),
// and the limits named in the usage error (exit 2) for sizes and shininesses out of range.
TEST(SimCli, TradeoffTakesASizeAndNamesTheLimits) {
    const result r = run("tradeoff --scenes cube --frames 1 -q --size 320x200 --out-dir trade_size");
    ASSERT_EQ(r.code, 0) << r.err;
    std::ifstream csv(scratch() + "/trade_size/tradeoff.csv");
    std::string header, line;
    ASSERT_TRUE(std::getline(csv, header));
    ASSERT_TRUE(std::getline(csv, line));
    EXPECT_EQ(line.rfind("cube,flat,", 0), 0u) << line;
    q3d::sim::image_rgb heat;
    std::string err;
    ASSERT_TRUE(read_png(scratch() + "/trade_size/heat-cube-p.png", heat, err)) << err;
    EXPECT_EQ(heat.width, 320);
    EXPECT_EQ(heat.height, 200);
    for (const char* bad : {"--size 0x200", "--size 4097x10", "--shininess 0", "--shininess 1025"}) {
        const result b = run(std::string("tradeoff --scenes cube --frames 1 -q --out-dir trade_bad ") + bad);
        EXPECT_EQ(b.code, 2) << bad;
        EXPECT_NE(b.err.find(std::string(bad).substr(0, std::string(bad).find(' '))), std::string::npos) << b.err;
        EXPECT_TRUE(b.err.find("1..4096") != std::string::npos || b.err.find("1..1024") != std::string::npos) << b.err;
    }
}

TEST(SimCli, OverdrawViewCountsFragments) {
    ASSERT_TRUE(render_available()) << "q3d-sim render fails on the cube";
    // The fan covers the viewport and beyond: a watertight rasterizer writes every pixel exactly once.
    const result r = run("render --scene fan --seed 3 --cull none --view overdraw --size 97x61 -o fan.png");
    ASSERT_EQ(r.code, 0) << r.err;
    q3d::sim::image_rgb img;
    std::string err;
    ASSERT_TRUE(read_png(scratch() + "/fan.png", img, err)) << err;
    std::size_t not_once = 0;
    for (const q3d::rgb8& p : img.pixels) not_once += p.r != 1;
    EXPECT_EQ(not_once, 0u);
}

TEST(SimCli, DemoWritesItsPngAndReports) {
    ASSERT_TRUE(render_available()) << "q3d-sim render fails on the cube";
    std::remove((scratch() + "/q3d-demo.png").c_str());
    const result r = run("");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(exists(scratch() + "/q3d-demo.png"));
    for (const char* s : {"q3d-demo.png", "time per frame", "error vs reference"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(SimCli, AnimateWritesFramesAndASheet) {
    ASSERT_TRUE(render_available()) << "q3d-sim render fails on the cube";
    const result r = run("animate --scene cube --frames 4 --size 32x32 -o spin");
    EXPECT_EQ(r.code, 0) << r.err;
    for (const char* f : {"spin-000.png", "spin-001.png", "spin-002.png", "spin-003.png", "spin-sheet.png"})
        EXPECT_TRUE(exists(scratch() + "/" + f)) << f;
    EXPECT_EQ(r.err.find('\r'), std::string::npos);  // no progress line when stderr is not a terminal
}

// Errors that must not pass as success.
TEST(SimCli, PngWriteFailuresFail) {
    for (const char* cmd : {"render --scene cube --size 16x16 -o /dev/full", "-o /dev/full --size 16x16",
                            "panel --pattern -o /dev/full"}) {
        const result r = run(cmd);
        EXPECT_EQ(r.code, 1) << cmd << "\n" << r.err;
        EXPECT_NE(r.err.find("/dev/full"), std::string::npos) << cmd << "\n" << r.err;
    }
    write_file(scratch() + "/one.png", "");
    ASSERT_EQ(run("render --scene cube --size 16x16 -o one.png").code, 0);
    const result d = run("diff one.png one.png --heatmap /dev/full");
    EXPECT_EQ(d.code, 1) << d.err;
}

TEST(SimCli, OptionsThatWouldBeIgnoredAreUsageErrors) {
    EXPECT_EQ(run("render --scene cube --k 4 -o k.png").code, 2);
    EXPECT_EQ(run("render --scene cube --budget 2 --shading phong -o b.png").code, 2);
    EXPECT_EQ(run("render --scene cube --k 4 --shading combined --size 16x16 -o k.png").code, 0);
    EXPECT_EQ(run("render --scene cube --reference --format rgb565 -o r.png").code, 2);
    const result bogus = run("panel --scene bogus");
    EXPECT_EQ(bogus.code, 2);
    EXPECT_NE(bogus.err.find("teapot"), std::string::npos) << bogus.err;  // the list of scenes
}

TEST(SimCli, OffsetFaultWithoutOffsetsSaysSo) {
    const result r = run("panel --panel ili9341 --pattern --fault offset -o fault.png");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("no offset in rotation 0"), std::string::npos) << r.err;
}

// Never a silent blank; the camera options.
TEST(SimCli, BlankFramesAreExplained) {
    write_file(scratch() + "/side.obj", "v 0 -1 -1\nv 0 1 -1\nv 0 1 1\nv 0 -1 1\nf 1 2 3 4\n");
    const result edge = run("render --mesh side.obj --yaw 0 --pitch 0 --size 32x32 -o side.png");
    EXPECT_EQ(edge.code, 0) << edge.err;
    EXPECT_NE(edge.err.find("blank"), std::string::npos) << edge.err;
    EXPECT_NE(edge.err.find("edge-on"), std::string::npos) << edge.err;
    const result shown = run("render --mesh side.obj --size 32x32 -o side.png");  // the three-quarter default
    EXPECT_EQ(shown.code, 0) << shown.err;
    EXPECT_EQ(shown.err.find("blank"), std::string::npos) << shown.err;
    // A Y-up ground plane turned about x is seen; --cull auto lights its back too.
    write_file(scratch() + "/ground.obj", "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 4 3 2\n");
    const result spin = run("animate --mesh ground.obj --axis x --frames 4 --size 24x24 -o ground");
    EXPECT_EQ(spin.code, 0) << spin.err;
    EXPECT_EQ(spin.err.find("blank"), std::string::npos) << spin.err;
    const result cam = run("render --scene cube --yaw 30 --pitch -20 --roll 10 --distance 4 --fov 30 --size 24x24 -o c.png");
    EXPECT_EQ(cam.code, 0) << cam.err;
}

// The 18-bit panel gets 6 bits per channel.
TEST(SimCli, Rgb666RendersAndTheIli9488GlassHasSixBits) {
    EXPECT_EQ(run("render --scene sphere --format rgb666 --size 32x32 -o s666.png").code, 0);
    const result r = run("panel --panel ili9488 --scene sphere -o g666.png");
    ASSERT_EQ(r.code, 0) << r.err;
    q3d::sim::image_rgb img;
    std::string err;
    ASSERT_TRUE(read_png(scratch() + "/g666.png", img, err)) << err;
    bool six_bit_red = false;  // RGB565's red has 5 bits: its expanded values have bit 2 = bit 7
    for (const q3d::rgb8& p : img.pixels) six_bit_red |= (p.r >> 2 & 1) != (p.r >> 7 & 1);
    EXPECT_TRUE(six_bit_red);
    // Against an RGB888 render of the same frame: RGB666's quantisation only (<= 3 LSB; RGB565 gave 7).
    ASSERT_EQ(run("render --scene sphere --size " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                  " -o g888.png").code, 0);
    q3d::sim::image_rgb ref;
    ASSERT_TRUE(read_png(scratch() + "/g888.png", ref, err)) << err;
    ASSERT_EQ(ref.pixels.size(), img.pixels.size());
    int worst = 0;
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const int a = (&img.pixels[i].r)[c], b = (&ref.pixels[i].r)[c];
            worst = std::max(worst, a > b ? a - b : b - a);
        }
    EXPECT_LE(worst, 3);
}

} // namespace

namespace {

const char* const cube_off_text =
    "OFF\n8 6 0\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

} // namespace

TEST(SimCli, AnyFormatRendersOrIsRefusedWithTheReason) {
    write_file(scratch() + "/cube.off", cube_off_text);
    const result r = run("render --mesh cube.off --size 32x32 -o cube-off.png");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    const result m = run("meshc cube.off --crease 30 --name cube_off -o cube_off.hpp");
    EXPECT_EQ(m.code, 0) << m.err;
    EXPECT_NE(m.out.find("24 vertices, 12 triangles"), std::string::npos) << m.out;
    write_file(scratch() + "/broken.dae", "<COLLADA><library");
    const result bad = run("render --mesh broken.dae -o broken.png");
    EXPECT_EQ(bad.code, 1);
    EXPECT_NE(bad.err.find("q3d-sim: broken.dae: assimp cannot read it: "), std::string::npos) << bad.err;
    const result usage = run("render --scene cube --crease 30");
    EXPECT_EQ(usage.code, 2);
    EXPECT_NE(usage.err.find("--crease reads a mesh file"), std::string::npos) << usage.err;
}

TEST(SimCli, SimplifyAndLevelsReportTheirCost) {
    const result r = run("render --mesh " + std::string(Q3D_SOURCE_DIR) +
                         "/host_sim/assets/bunny.obj --max-triangles 1000 --size 32x32 -o small-bunny.png");
    EXPECT_EQ(r.code, 0) << r.err;
    for (const char* s : {"simplified to 1000 triangles", "(from 3674, 1839)", "% of the size", "dB against the full mesh"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << " in " << r.out;
    const result lods = run("meshc --scene bunny --lods 3 --name bunny3 -o bunny3.hpp");
    EXPECT_EQ(lods.code, 0) << lods.err;
    for (const char* s : {"level 0: 3674 triangles", "level 1: ", "level 2: ", "at 0.25 of the 240x240 frame"})
        EXPECT_NE(lods.out.find(s), std::string::npos) << s << " in " << lods.out;
    const std::string h = slurp(scratch() + "/bunny3.hpp");
    for (const char* s : {"inline constexpr std::uint32_t bunny3_lod_count = 3;",
                          "inline constexpr q3d::mesh bunny3_lods[3]",
                          "bunny3_lod2_indices", "inline constexpr q3d::mesh bunny3 = bunny3_lods[0];"})
        EXPECT_NE(h.find(s), std::string::npos) << s;
}

TEST(SimCli, AThinMeshIsSeenFaceOnByDefault) {
    // A plate 0.3 degrees from edge-on: a blank frame (or a dotted line) explained as edge-on, and the
    // plate itself in the default view.
    write_file(scratch() + "/tilted.obj",
               "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
    const result plain = run("render --mesh tilted.obj --yaw 89.7 --pitch 0 --size 240x240 -o tilted-plain.png");
    EXPECT_EQ(plain.code, 0) << plain.err;
    EXPECT_NE(plain.err.find("2 seen edge-on"), std::string::npos) << plain.err;
    const result faced = run("render --mesh tilted.obj --size 240x240 -o tilted.png");
    EXPECT_EQ(faced.code, 0) << faced.err;
    EXPECT_TRUE(faced.err.empty()) << faced.err;
}
