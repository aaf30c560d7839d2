// The accuracy claim at its extremes: every built-in scene at 240x240, 320x240 and 480x320, shininess
// 1, 2, 32, 256, 1023 and 1024, with the scenes' point light and without it, against the double
// reference. Phong stays within 1 LSB everywhere; adaptive within its budget + 1 LSB at 0.5, 1, 4
// and 8 LSB. One test per scene, so that ctest runs them side by side; each prints its worst cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

#include "image/metrics.hpp"
#include "render/render.hpp"
#include "scenes/scenes.hpp"

using namespace q3d;
using namespace q3d::sim;

namespace {

constexpr std::pair<int, int> sizes[] = {{240, 240}, {320, 240}, {480, 320}};
constexpr int shininesses[] = {1, 2, 32, 256, 1023, 1024};
constexpr double budgets[] = {0.5, 1.0, 4.0, 8.0};

image_rgb draw(const host_mesh& m, const render_options& o) {
    image_rgb img;
    std::string err;
    EXPECT_TRUE(render(m, o, img, err)) << err;
    return img;
}

// The largest error of phong and of each adaptive budget over every size, shininess and light set.
struct worst_errors {
    int phong = 0;
    int adaptive[std::size(budgets)] = {};
};

void sweep(const std::string& scene) {
    host_mesh m;
    std::string err;
    ASSERT_TRUE(make_scene_mesh(scene, 1, m, err)) << err;
    worst_errors worst;
    for (const auto& [w, h] : sizes)
        for (const int n : shininesses)
            for (const bool point : {false, true}) {
                render_options o;
                o.width = w;
                o.height = h;
                o.shininess = n;
                o.point_light = point;
                o.reference = true;
                const image_rgb ref = draw(m, o);
                o.reference = false;
                o.shading = shading_mode::phong;
                const int ep = compare(draw(m, o), ref).max_abs;
                const std::string cell = scene + " " + std::to_string(w) + "x" + std::to_string(h) + " n=" +
                                         std::to_string(n) + (point ? " dir+point" : " dir");
                EXPECT_LE(ep, 1) << cell << " phong";
                worst.phong = std::max(worst.phong, ep);
                o.shading = shading_mode::adaptive;
                for (std::size_t b = 0; b < std::size(budgets); ++b) {
                    o.budget_lsb = budgets[b];
                    const int ea = compare(draw(m, o), ref).max_abs;
                    EXPECT_LE(ea, budgets[b] + 1.0) << cell << " adaptive " << budgets[b] << " LSB";
                    worst.adaptive[b] = std::max(worst.adaptive[b], ea);
                }
            }
    std::printf("%-9s worst max error (LSB) over 3 sizes x 6 shininesses x 2 light sets: phong %d, adaptive "
                "0.5/1/4/8 LSB %d/%d/%d/%d\n",
                scene.c_str(), worst.phong, worst.adaptive[0], worst.adaptive[1], worst.adaptive[2],
                worst.adaptive[3]);
}

class AccuracySweep : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(AccuracySweep, WithinTheClaimAtEverySizeAndShininess) { sweep(GetParam()); }

INSTANTIATE_TEST_SUITE_P(EveryScene, AccuracySweep, ::testing::ValuesIn(scene_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });
