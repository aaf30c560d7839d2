// tests/sim/test_extreme_scenes.cpp - random extreme scenes through every shading mode: meant for the
// sanitize preset (UBSan, no recovery), where any signed overflow in lib/ fails the run. Scale
// 1e-3..3e4, near plane 1.6e-5..1e2, random fov, aspect, shininess, k, budget, local viewer, eye and
// point-light positions. Found: the point-light subtraction in shade/evaluate.hpp light_at (a vertex
// saturated to +-2^31 by view_position minus the light position overflowed).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "q3d/depth.hpp"
#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/math/rotation.hpp"
#include "q3d_seed.hpp"
#include "render/draw_modes.hpp"
#include "scenes/scenes.hpp"

namespace {

using namespace q3d;
using namespace q3d::sim;

q16_16 qd(double v) {
    const double r = std::round(v * 65536.0);
    return q16_16::from_raw(static_cast<std::int32_t>(r > 2147483647.0 ? 2147483647.0 : (r < -2147483647.0 ? -2147483647.0 : r)));
}

double log_uniform(std::mt19937& rng, double lo, double hi) {
    std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
    return std::exp(u(rng));
}

// The scene's camera, model and lights replaced by random extremes; false when lib/ refuses the setup
// (a refusal is a status, which is fine: the sweep is about what happens when it accepts).
bool randomize(scene_setup& s, std::mt19937& rng, bool local_viewer) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double scale = log_uniform(rng, 1e-3, 3e4);
    const double eye_d = log_uniform(rng, 1e-2, 8e3);
    const vec3_16 eye{qd(u(rng) * eye_d), qd(u(rng) * eye_d), qd(eye_d)};
    const vec3_16 target{qd(u(rng)), qd(u(rng)), qd(u(rng))}, up{qd(0), qd(1), qd(0)};
    const double near_plane = log_uniform(rng, 1.6e-5, 1e2);
    const int fov = 5 + static_cast<int>(rng() % 170);
    const double aspect = log_uniform(rng, 0.1, 10.0);
    mat4 view{}, proj{};
    if (look_at(eye, target, up, view) != status::ok) return false;
    if (perspective(degrees(fov), qd(aspect), qd(near_plane), qd(near_plane * log_uniform(rng, 1.5, 1e6)), proj) !=
        status::ok)
        return false;
    const mat4 model = rotation_y(static_cast<std::uint16_t>(rng())) * scale_matrix(qd(scale));
    s.st = shade::rigid_shade_transform(make_transform(s.mesh, model, view, proj), 12);
    shade::light_set<scene_max_lights> ls{};
    shade::light pt{};
    pt.kind = shade::light_kind::point;
    pt.vector = {qd(u(rng) * 1000), qd(u(rng) * 1000), qd(u(rng) * 1000)};
    ls.add(pt);
    shade::light dir{};
    dir.vector = {qd(u(rng)), qd(u(rng)), qd(1)};
    ls.add(dir);
    ls.viewer = local_viewer ? shade::viewer_kind::local : shade::viewer_kind::infinite;
    s.mat.shininess = 1 + static_cast<int>(rng() % shade::max_shininess);
    const int bits = shade::recommended_specular_bits(s.mat.shininess);
    s.spec_storage.assign(shade::specular_table::entries_for(bits), 0);
    return shade::prepare(ls, s.mat, s.st.position_frac_bits, s.lt) == status::ok &&
           shade::prepare_specular(s.spec, s.spec_storage.data(), s.spec_storage.size(), bits, s.mat.shininess) ==
               status::ok;
}

// A far, large scene: eye (3000, 0, 5000), a sphere of radius 3000, gouraud with a point
// light; view_position saturates the far vertices to -(2^31 - 1) (UBSan: 1572864 - -2147483647).
TEST(ExtremeScenes, FarVertexOppositeAPointLight) {
    host_mesh sphere;
    std::string err;
    ASSERT_TRUE(make_scene_mesh("sphere", 1, sphere, err)) << err;
    scene_params p;
    p.width = p.height = 48;
    scene_setup s;
    ASSERT_TRUE(make_scene_setup(sphere, p, s, err)) << err;
    mat4 view{}, proj{};
    ASSERT_EQ(look_at({qd(3000), qd(0), qd(5000)}, {qd(0), qd(0), qd(0)}, {qd(0), qd(1), qd(0)}, view), status::ok);
    ASSERT_EQ(perspective(degrees(40), qd(1), qd(0.5), qd(10), proj), status::ok);
    s.st = shade::rigid_shade_transform(make_transform(s.mesh, scale_matrix(qd(3000)), view, proj), 12);
    ASSERT_EQ(shade::prepare(s.lights, s.mat, s.st.position_frac_bits, s.lt), status::ok);
    vertex_caches vc(s.mesh.vertex_count);
    mode_params mp;
    mp.mode = shading_mode::gouraud;
    std::vector<rgb888> px(48 * 48);
    std::vector<std::uint16_t> z(px.size(), 0xFFFF);
    framebuffer<rgb888> fb(px.data(), 48, 48);
    depth_buffer depth(z.data(), 48, 48);
    EXPECT_EQ(draw_mode(s, s.cfg, mp, fb, &depth, vc), status::ok);
}

TEST(ExtremeScenes, EveryModeDrawsWithoutUndefinedBehaviour) {
    std::mt19937 rng(q3d_test::seed("ExtremeScenes"));
    host_mesh sphere;
    std::string err;
    ASSERT_TRUE(make_scene_mesh("sphere", 1, sphere, err)) << err;
    constexpr int w = 40, h = 30;
    int drawn = 0;
    for (int i = 0; i < 60; ++i) {
        scene_params p;
        p.width = w;
        p.height = h;
        scene_setup s;
        ASSERT_TRUE(make_scene_setup(sphere, p, s, err)) << err;
        if (!randomize(s, rng, (rng() & 1) != 0)) continue;
        vertex_caches vc(s.mesh.vertex_count);
        mode_params mp;
        mp.k = static_cast<int>(rng() % 9);
        mp.budget_q8 = rng() % (256u * 64u);
        for (int mode = 0; mode < 5; ++mode) {
            mp.mode = static_cast<shading_mode>(mode);
            std::vector<rgb888> px(std::size_t(w) * h);
            std::vector<std::uint16_t> z(px.size(), 0xFFFF);
            framebuffer<rgb888> fb(px.data(), w, h);
            depth_buffer depth(z.data(), w, h);
            const status st = draw_mode(s, s.cfg, mp, fb, &depth, vc);
            EXPECT_TRUE(st == status::ok || st == status::bad_argument) << to_string(st);
        }
        ++drawn;
    }
    EXPECT_GT(drawn, 30);  // most random setups are accepted, so the sweep does draw
}

} // namespace
