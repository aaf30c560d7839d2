// tests/shade/test_adaptive_scene_slack.cpp - the slack of adaptive's level (a) bound on the standard
// scenes: per visible triangle of sphere, torus, teapot and bunny (240x240, one
// directional light, viewer at infinity, n = 32), the predicted error of interpolating the whole
// triangle (the least of whole_triangle_error and the quick tests' level_error, as the shader decides)
// against the error observed when it is drawn that way.
//
// Observed: the scene drawn by adaptive with an unlimited budget (every triangle whose bound is finite
// takes level (a)) against phong, both lib, per pixel; each pixel's error goes to the triangle that
// is visible there (an id pass with the same depth planes, so the same winner). As in the random test
// (test_adaptive.cpp, WholeTriangleBoundSlack) the 8-bit error includes up to 1 LSB of rounding, so
// the bound is compared with error - 1, and triangles within rounding (error < 2) give no ratio.
// The histogram of predicted / observed is printed (docs/shading.md quotes it); a ratio below 1 would
// be a broken bound and fails the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "q3d/depth.hpp"
#include "q3d/shade/adaptive.hpp"
#include "q3d/shade/adaptive_whole.hpp"
#include "q3d/shade/draw.hpp"
#include "q3d/shade/writer.hpp"
#include "render/scene_setup.hpp"
#include "scenes/scenes.hpp"

using namespace q3d;
using namespace q3d::sim;

namespace {

constexpr unsigned features = shade::feature_specular;  // one directional light, viewer at infinity

// Writes, where the depth test passes, the index of the triangle being drawn (set by the hook).
struct id_shader {
    static constexpr bool uses_depth = true;
    depth_buffer* depth;
    std::vector<int>* ids;
    int width;
    int current = -1;
    template <int NV>
    void operator()(const span<NV>& s) {
        shade::depth_cursor<depth_buffer> z(depth, s);
        for (int x = s.x0; x < s.x1; ++x)
            if (z.pass(x)) (*ids)[std::size_t(s.y) * std::size_t(width) + std::size_t(x)] = current;
    }
};

struct frame {
    std::vector<rgb888> px;
    std::vector<std::uint16_t> z;
    framebuffer<rgb888> fb;
    depth_buffer depth;
    frame(int w, int h)
        : px(std::size_t(w) * std::size_t(h)), z(px.size(), 0xFFFF), fb(px.data(), w, h), depth(z.data(), w, h) {}
};

// The visible triangle at every pixel (-1: none) and the vertex indices of each drawn triangle.
std::vector<int> visible_triangles(const scene_setup& s, std::vector<std::array<std::uint32_t, 3>>& tris) {
    const int w = s.cfg.width, h = s.cfg.height;
    std::vector<int> ids(std::size_t(w) * std::size_t(h), -1);
    std::vector<std::uint16_t> z(ids.size(), 0xFFFF);
    depth_buffer depth(z.data(), w, h);
    id_shader shader{&depth, &ids, w};
    const auto vertex = [&](std::uint32_t i) {
        clip_vertex<0> c{};
        c.pos = transform_vertex(s.st.xf.mvp, s.mesh, i);
        return c;
    };
    const auto hook = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, const clip_vertex<0>*) {
        tris.push_back({a, b, c});
        shader.current = static_cast<int>(tris.size() - 1);
        return true;
    };
    EXPECT_EQ(draw_indexed<0>(s.mesh, s.cfg, vertex, hook, shader), status::ok);
    return ids;
}

int histogram_bin(double ratio) {
    return ratio < 1 ? 0 : ratio < 2 ? 1 : ratio < 4 ? 2 : ratio < 8 ? 3 : ratio < 16 ? 4 : 5;
}

} // namespace

TEST(ShadeAdaptive, WholeTriangleBoundSlackOnStandardScenes) {
    for (const char* name : {"sphere", "torus", "teapot", "bunny"}) {
        host_mesh hm;
        std::string err;
        ASSERT_TRUE(make_scene_mesh(name, 1, hm, err)) << err;
        scene_params p;
        p.point_light = false;
        scene_setup s;
        ASSERT_TRUE(make_scene_setup(hm, p, s, err)) << err;
        ASSERT_EQ(s.lt.features, features) << name;
        const int w = s.cfg.width, h = s.cfg.height;

        frame whole(w, h), phong(w, h);
        shade::adaptive_tuning every_size;  // level (a) on every triangle with a finite bound, however small
        every_size.whole_min_pixels = 0;
        ASSERT_EQ(shade::draw_adaptive_tuned<features>(every_size, s.mesh, s.st, s.cfg, s.lt, s.spec, whole.fb,
                                                       &whole.depth, 0xFFFFFFFFu),
                  status::ok);
        ASSERT_EQ(shade::draw_phong<features>(s.mesh, s.st, s.cfg, s.lt, s.spec, phong.fb, &phong.depth), status::ok);
        std::vector<std::array<std::uint32_t, 3>> tris;
        const std::vector<int> ids = visible_triangles(s, tris);

        std::vector<int> observed(tris.size(), 0), pixels(tris.size(), 0);
        for (std::size_t i = 0; i < ids.size(); ++i) {
            if (ids[i] < 0) continue;
            ++pixels[std::size_t(ids[i])];
            const rgb888 a = whole.px[i], b = phong.px[i];
            const int e = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            observed[std::size_t(ids[i])] = std::max(observed[std::size_t(ids[i])], e);
        }
        const shade::eval_noise noise{3, 3, shade::table_error15(s.lt.shininess, s.spec.bits())};
        shade::whole_tests<shade::default_max_lights> quick_tests;
        quick_tests.prepare(s.lt, true, noise, 0);
        int hist[6] = {0, 0, 0, 0, 0, 0}, visible = 0, covered = 0, within_rounding = 0, not_whole = 0;
        // Per budget (1, 4 LSB): visible triangles the bound admits to level (a), and those a perfect
        // bound would (observed error <= budget + 1, the rounding), with their pixels.
        const int budgets[2] = {1, 4};
        int admitted[2] = {0, 0}, could[2] = {0, 0}, admitted_px[2] = {0, 0}, could_px[2] = {0, 0};
        for (std::size_t t = 0; t < tris.size(); ++t) {
            if (pixels[t] == 0) continue;  // culled or hidden
            covered += pixels[t];
            ++visible;
            std::int32_t n[3][3];
            for (int c = 0; c < 3; ++c) {
                const vec3_n v = shade::view_normal(s.mesh, s.st, tris[t][std::size_t(c)]);
                n[c][0] = v.x.raw();
                n[c][1] = v.y.raw();
                n[c][2] = v.z.raw();
            }
            const std::int32_t* nv[3] = {n[0], n[1], n[2]};
            // The bound as the shader decides with it: the least of whole_triangle_error and the quick
            // tests' level_error (the curvature form from above, the split bound).
            std::uint64_t predicted = shade::whole_triangle_error(s.lt, true, noise, nv);
            shade::whole_geometry<shade::default_max_lights> g;
            if (shade::measure_whole(s.lt, nv, g)) {
                const std::uint64_t quick = quick_tests.level_error(s.lt, g);
                predicted = quick < predicted ? quick : predicted;
            }
            for (int b = 0; b < 2; ++b) {
                const bool fits = predicted <= std::uint64_t(budgets[b]) * 256u, ok = observed[t] <= budgets[b] + 1;
                EXPECT_FALSE(fits && !ok) << name << " triangle " << t;
                admitted[b] += fits;
                admitted_px[b] += fits ? pixels[t] : 0;
                could[b] += ok;
                could_px[b] += ok ? pixels[t] : 0;
            }
            if (predicted > 0xFFFFFFFFu) {
                ++not_whole;
                continue;
            }
            if (observed[t] < 2) {
                ++within_rounding;
                continue;
            }
            const double ratio = double(predicted) / 256.0 / double(observed[t] - 1);
            EXPECT_GE(ratio, 1.0) << name << " triangle " << t;
            ++hist[histogram_bin(ratio)];
        }
        std::printf("%-7s level (a) predicted / observed, %d visible triangles: <1: %d, 1-2: %d, 2-4: %d, "
                    "4-8: %d, 8-16: %d, >=16: %d (error within rounding: %d, bound not finite: %d; %d pixels)\n",
                    name, visible, hist[0], hist[1], hist[2], hist[3], hist[4], hist[5], within_rounding, not_whole, covered);
        for (int b = 0; b < 2; ++b)
            std::printf("%-7s budget %d LSB: the bound admits %d triangles (%d pixels) to level (a); a perfect bound "
                        "would admit %d (%d pixels)\n",
                        name, budgets[b], admitted[b], admitted_px[b], could[b], could_px[b]);
    }
}
