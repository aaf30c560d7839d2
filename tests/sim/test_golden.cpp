// tests/sim/test_golden.cpp - golden hashes of the default scenes' renders, bit-exact (the pipeline is
// integer, so any change in output is a change in code). The hashes live in tests/sim/golden.txt.
//
// To update after an intended change of the output:
//   Q3D_UPDATE_GOLDEN=1 <build>/tests/sim/q3d_sim_golden
// rewrites golden.txt from the current renders; review `git diff tests/sim/golden.txt` and commit it.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "render/render.hpp"
#include "scenes/scenes.hpp"

namespace {

using namespace q3d::sim;

struct golden_case {
    std::string name;
    std::string scene;
    render_options opt;
};

render_options with(void (*tweak)(render_options&)) {
    render_options o;
    tweak(o);
    return o;
}

std::vector<golden_case> cases() {
    std::vector<golden_case> c;
    for (const std::string& s : scene_names()) c.push_back({s + "/default", s, render_options{}});
    c.push_back({"teapot/flat", "teapot", with([](render_options& o) { o.shading = shading_mode::flat; })});
    c.push_back({"teapot/gouraud", "teapot", with([](render_options& o) { o.shading = shading_mode::gouraud; })});
    c.push_back({"teapot/phong", "teapot", with([](render_options& o) { o.shading = shading_mode::phong; })});
    c.push_back({"teapot/combined-k2", "teapot", with([](render_options& o) { o.shading = shading_mode::combined; o.k = 2; })});
    c.push_back({"teapot/rgb565", "teapot", with([](render_options& o) { o.format = pixel_format::rgb565; })});
    c.push_back({"teapot/gray8", "teapot", with([](render_options& o) { o.format = pixel_format::gray8; })});
    c.push_back({"teapot/band16", "teapot", with([](render_options& o) { o.band_lines = 16; })});
    c.push_back({"teapot/320x240-turn", "teapot", with([](render_options& o) { o.width = 320; o.height = 240; o.turn = 0x2000; })});
    c.push_back({"teapot/depth", "teapot", with([](render_options& o) { o.view = view_mode::depth; })});
    c.push_back({"teapot/normals", "teapot", with([](render_options& o) { o.view = view_mode::normals; })});
    c.push_back({"teapot/overdraw", "teapot", with([](render_options& o) { o.view = view_mode::overdraw; o.cull_back = false; })});
    c.push_back({"fan/overdraw-seed7", "fan", with([](render_options& o) { o.view = view_mode::overdraw; o.seed = 7; })});
    return c;
}

std::map<std::string, std::string> read_golden(const std::string& path) {
    std::map<std::string, std::string> g;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::string name, hash_text;
        if (s >> name >> hash_text) g[name] = hash_text;
    }
    return g;
}

const char* header =
    "# tests/sim/golden.txt - FNV-1a 64 hashes (q3d::sim::hash) of q3d-sim renders, bit-exact.\n"
    "# Each case is a scene with the default render_options (240x240, adaptive, rgb888) unless named.\n"
    "# Update after an intended output change: Q3D_UPDATE_GOLDEN=1 <build>/tests/sim/q3d_sim_golden,\n"
    "# then review the diff of this file and commit it with the change that caused it.\n";

TEST(SimGolden, DefaultScenesRenderBitExact) {
    const bool update = std::getenv("Q3D_UPDATE_GOLDEN") && std::string(std::getenv("Q3D_UPDATE_GOLDEN")) == "1";
    const std::map<std::string, std::string> golden = read_golden(Q3D_GOLDEN_FILE);
    std::string fresh = header;
    for (const golden_case& c : cases()) {
        host_mesh mesh;
        std::string err;
        ASSERT_TRUE(make_scene_mesh(c.scene, c.opt.seed, mesh, err)) << err;
        std::uint64_t h = 0;
        if (c.opt.view == view_mode::overdraw) {
            image_gray g;
            ASSERT_TRUE(render_overdraw(mesh, c.opt, g, err)) << c.name << ": " << err;
            h = hash(g);
        } else {
            image_rgb img;
            ASSERT_TRUE(render(mesh, c.opt, img, err)) << c.name << ": " << err;
            h = hash(img);
        }
        char text[17];
        std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
        char line[128];
        std::snprintf(line, sizeof line, "%-24s %s\n", c.name.c_str(), text);
        fresh += line;
        if (update) continue;
        const auto it = golden.find(c.name);
        if (it == golden.end()) {
            ADD_FAILURE() << c.name << ": no golden hash (run with Q3D_UPDATE_GOLDEN=1 to record " << text << ")";
            continue;
        }
        EXPECT_EQ(it->second, text) << c.name << " renders differently; if intended, update with Q3D_UPDATE_GOLDEN=1";
    }
    // Band rendering must not change a pixel.
    const auto band = fresh.find("teapot/band16"), full = fresh.find("teapot/default");
    if (band != std::string::npos && full != std::string::npos)
        EXPECT_EQ(fresh.substr(band + 25, 16), fresh.substr(full + 25, 16)) << "band rendering differs from full frame";
    if (update) {
        std::ofstream out(Q3D_GOLDEN_FILE);
        out << fresh;
        std::printf("golden hashes written to %s\n", Q3D_GOLDEN_FILE);
    }
}

} // namespace
