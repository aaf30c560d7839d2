// The front door (q3d/scene.hpp): prepare + draw give what the calls underneath give, in every mode,
// in bands as in one frame; the scene's errors.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "q3d/meshes/cube.hpp"
#include "q3d/meshes/icosphere.hpp"
#include "q3d/scene.hpp"
#include "scene_support.hpp"

namespace {

using q3d::shading;

using q3d_test::fnv;
using q3d_test::sphere;

template <class Scene>
std::vector<q3d::rgb565> full_frame(const Scene& sc, int w, int h) {
    std::vector<q3d::rgb565> px(std::size_t(w) * h, q3d::rgb565{0});
    std::vector<std::uint16_t> z(px.size(), 0xFFFF);
    q3d::framebuffer<q3d::rgb565> fb(px.data(), w, h);
    q3d::depth_buffer db(z.data(), w, h);
    EXPECT_EQ(q3d::draw(sc, fb, &db), q3d::status::ok);
    return px;
}

TEST(Scene, DrawIsTheCallUnderneath) {
    sphere s;
    q3d::scene<2> sc;
    sc.model = s.m;
    sc.yaw = 7000;
    q3d::shade::light pt{};
    pt.kind = q3d::shade::light_kind::point;
    pt.vector = {q3d::q16_16::from_int(1), q3d::q16_16::from_int(1), q3d::q16_16::from_int(-1)};
    pt.color = {150, 120, 100};
    sc.lights.add(pt);
    ASSERT_EQ(q3d::prepare(sc, 200, 160), q3d::status::ok);
    EXPECT_EQ(sc.lt.features, q3d::shade::feature_specular | q3d::shade::feature_point_lights);
    const std::vector<q3d::rgb565> a = full_frame(sc, 200, 160);
    std::vector<q3d::rgb565> b(a.size(), q3d::rgb565{0});
    std::vector<std::uint16_t> z(a.size(), 0xFFFF);
    q3d::framebuffer<q3d::rgb565> fb(b.data(), 200, 160);
    q3d::depth_buffer db(z.data(), 200, 160);
    constexpr unsigned F = q3d::shade::feature_specular | q3d::shade::feature_point_lights;
    ASSERT_EQ(q3d::shade::draw_phong<F>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, fb, &db), q3d::status::ok);
    EXPECT_EQ(fnv(a), fnv(b));
    int lit = 0;
    for (q3d::rgb565 p : a) lit += p.v != 0;
    EXPECT_GT(lit, 200 * 160 / 4);
}

TEST(Scene, EveryModeDrawsInBandsAsInOneFrame) {
    sphere s;
    q3d::scene<> sc;
    sc.model = s.m;
    sc.pitch = 2000;
    for (const shading mode : {shading::flat, shading::gouraud, shading::phong, shading::combined, shading::adaptive}) {
        sc.mode = mode;
        ASSERT_EQ(q3d::prepare(sc, 96, 80), q3d::status::ok);
        const std::vector<q3d::rgb565> whole = full_frame(sc, 96, 80);
        for (const int lines : {1, 7, 16, 80}) {
            std::vector<q3d::rgb565> band(96 * std::size_t(lines)), glued;
            std::vector<std::uint16_t> zb(band.size());
            ASSERT_EQ(q3d::draw_bands(sc, band.data(), zb.data(), lines,
                                      [&](const q3d::framebuffer<q3d::rgb565>& b) {
                                          glued.insert(glued.end(), b.data(), b.data() + 96 * b.height());
                                          return q3d::status::ok;
                                      }),
                      q3d::status::ok);
            EXPECT_EQ(fnv(glued), fnv(whole)) << "mode " << int(mode) << ", " << lines << " lines";
        }
    }
}

TEST(Scene, OneModeCompiledInIsTheSame) {
    q3d::scene<1, 0> sc;  // no specular table: a Gouraud-only scene
    sc.model = q3d::meshes::cube();
    sc.material.specular = {0, 0, 0};
    sc.mode = shading::gouraud;
    sc.yaw = 3000;
    ASSERT_EQ(q3d::prepare(sc, 64, 64), q3d::status::ok);
    std::vector<q3d::rgb565> px(64 * 64, q3d::rgb565{0});
    q3d::framebuffer<q3d::rgb565> fb(px.data(), 64, 64);
    ASSERT_EQ((q3d::draw<shading::gouraud, 0>(sc, fb, nullptr)), q3d::status::ok);
    std::vector<q3d::rgb565> px2(64 * 64, q3d::rgb565{0});
    q3d::framebuffer<q3d::rgb565> fb2(px2.data(), 64, 64);
    ASSERT_EQ(q3d::draw(sc, fb2, nullptr), q3d::status::ok);
    EXPECT_EQ(fnv(px), fnv(px2));
}

TEST(Scene, Errors) {
    q3d::scene<1, 0> sc;
    EXPECT_EQ(q3d::prepare(sc, 64, 64), q3d::status::bad_argument);  // no mesh
    sc.model = q3d::meshes::cube();
    EXPECT_EQ(q3d::prepare(sc, 0, 64), q3d::status::bad_argument);
    EXPECT_EQ(q3d::prepare(sc, 64, 64), q3d::status::unsupported);  // specular light, no table
    sc.material.specular = {0, 0, 0};
    EXPECT_EQ(q3d::prepare(sc, 64, 64), q3d::status::ok);
    sc.fill = q3d::q16_16{};
    EXPECT_EQ(q3d::prepare(sc, 64, 64), q3d::status::bad_argument);
    q3d::scene<> sp;
    sp.model = q3d::meshes::cube();
    sp.material.shininess = 0;
    EXPECT_EQ(q3d::prepare(sp, 64, 64), q3d::status::bad_argument);
    sp.material.shininess = 50;
    EXPECT_EQ(q3d::prepare(sp, 64, 64), q3d::status::ok);
    EXPECT_EQ(sp.spec_shininess, 50);
}

} // namespace
