// The accuracy targets (phong within 2 LSB and 50 dB, adaptive 1 LSB within 3) on the standard scenes
// (sphere, torus, teapot, bunny; 240x240; one directional + one point light; shininess 8, 32, 128;
// RGB888) against the double reference, plus whole-frame properties: bands == full frame, pixel
// formats, k = 0 == phong, tiny / huge triangles, a point light inside the mesh, the views.
#include <gtest/gtest.h>

#include <cstdio>
#include <utility>

#include "image/metrics.hpp"
#include "reference/reference.hpp"
#include "render/draw_modes.hpp"
#include "render/render.hpp"
#include "scenes/scenes.hpp"

using namespace q3d;
using namespace q3d::sim;

namespace {

host_mesh scene_mesh(const std::string& name) {
    host_mesh m;
    std::string err;
    EXPECT_TRUE(make_scene_mesh(name, 1, m, err)) << err;
    return m;
}

image_rgb draw(const host_mesh& m, render_options o) {
    image_rgb img;
    std::string err;
    EXPECT_TRUE(render(m, o, img, err)) << err;
    return img;
}

} // namespace

TEST(ShadeScenes, TargetsAgainstTheReference) {
    for (const char* name : {"sphere", "torus", "teapot", "bunny"}) {
        const host_mesh m = scene_mesh(name);
        for (int n : {8, 32, 128}) {
            render_options o;
            o.shininess = n;
            o.reference = true;
            const image_rgb ref = draw(m, o);
            o.reference = false;
            o.shading = shading_mode::phong;
            const image_error ep = compare(draw(m, o), ref);
            o.shading = shading_mode::adaptive;
            o.budget_lsb = 1.0;
            const image_error ea = compare(draw(m, o), ref);
            std::printf("%-7s n=%-3d phong: max %d PSNR %.1f | adaptive 1 LSB: max %d mean %.4f\n", name, n,
                        ep.max_abs, ep.psnr_db, ea.max_abs, ea.mean_abs);
            EXPECT_LE(ep.max_abs, 2) << name << " n " << n;
            EXPECT_GE(ep.psnr_db, 50.0) << name << " n " << n;
            EXPECT_LE(ea.max_abs, 3) << name << " n " << n;
            EXPECT_LE(ea.mean_abs, 0.5) << name << " n " << n;
        }
    }
}

TEST(ShadeScenes, CombinedK0IsPhongAndBandsAreFrames) {
    const host_mesh m = scene_mesh("torus");
    render_options o;
    o.shading = shading_mode::phong;
    const image_rgb ph = draw(m, o);
    o.shading = shading_mode::combined;
    o.k = 0;
    EXPECT_EQ(hash(draw(m, o)), hash(ph));
    for (shading_mode sm : {shading_mode::flat, shading_mode::gouraud, shading_mode::combined, shading_mode::adaptive}) {
        o.shading = sm;
        o.k = 3;
        o.band_lines = 0;
        const image_rgb full = draw(m, o);
        for (int lines : {1, 7, 16, 239}) {
            o.band_lines = lines;
            EXPECT_EQ(hash(draw(m, o)), hash(full)) << "bands of " << lines;
        }
    }
}

TEST(ShadeScenes, PixelFormatsQuantiseRgb888) {
    const host_mesh m = scene_mesh("sphere");
    render_options o;
    o.shading = shading_mode::combined;
    const image_rgb c888 = draw(m, o);
    o.format = pixel_format::rgb565;
    const image_rgb c565 = draw(m, o);
    o.format = pixel_format::gray8;
    const image_rgb g8 = draw(m, o);
    for (std::size_t i = 0; i < c888.pixels.size(); ++i) {
        const rgb8 p = c888.pixels[i];
        EXPECT_EQ(c565.pixels[i], rgb565::from_rgb8(p.r, p.g, p.b).to_rgb8());
        EXPECT_EQ(g8.pixels[i], gray8::from_rgb8(p.r, p.g, p.b).to_rgb8());
    }
}

TEST(ShadeScenes, ViewsAndBadOptions) {
    const host_mesh m = scene_mesh("teapot");
    render_options o;
    image_gray od;
    std::string err;
    ASSERT_TRUE(render_overdraw(m, o, od, err)) << err;
    int covered = 0, most = 0;
    for (std::uint8_t c : od.pixels) {
        covered += c > 0;
        most = c > most ? c : most;
    }
    EXPECT_GT(covered, 1000);
    EXPECT_GE(most, 1);
    for (view_mode v : {view_mode::depth, view_mode::normals, view_mode::overdraw}) {
        o.view = v;
        const image_rgb img = draw(m, o);
        EXPECT_EQ(img.width, 240);
    }
    o.view = view_mode::shaded;
    image_rgb img;
    o.k = 99;
    EXPECT_FALSE(render(m, o, img, err));
    o.k = 3;
    o.shininess = 0;
    EXPECT_FALSE(render(m, o, img, err));
    o.shininess = 32;
    o.reference = true;
    o.format = pixel_format::rgb565;
    EXPECT_FALSE(render(m, o, img, err));
}

// Tiny triangles (a far, dense fan of sub-pixel triangles) and huge ones (a triangle much larger than
// the frame, clipped by the guard band): defined output, phong still within 2 LSB of the reference.
TEST(ShadeScenes, TinyAndHugeTriangles) {
    host_mesh big;
    big.positions = {-16000, -16000, 0, 16000, -16000, 0, 0, 16000, 0};
    big.normals = {-6000, -6000, 14000, 6000, -6000, 14000, 0, 8000, 14300};
    big.indices = {0, 1, 2};
    big.scale = q16_16::from_int(20);  // 20x the unit size: far bigger than the view
    host_mesh tiny;
    for (int i = 0; i < 400; ++i) {
        const std::int16_t x = static_cast<std::int16_t>((i % 20) * 40 - 400), y = static_cast<std::int16_t>((i / 20) * 40 - 400);
        const std::uint16_t b = static_cast<std::uint16_t>(tiny.positions.size() / 3);
        for (int c = 0; c < 3; ++c) {
            tiny.positions.insert(tiny.positions.end(), {static_cast<std::int16_t>(x + (c == 1 ? 30 : 0)),
                                                         static_cast<std::int16_t>(y + (c == 2 ? 30 : 0)), 0});
            tiny.normals.insert(tiny.normals.end(), {static_cast<std::int16_t>(x * 4), static_cast<std::int16_t>(y * 4), 15000});
        }
        tiny.indices.insert(tiny.indices.end(), {b, static_cast<std::uint16_t>(b + 1), static_cast<std::uint16_t>(b + 2)});
    }
    for (const host_mesh* m : {&big, &tiny}) {
        render_options o;
        o.cull_back = false;
        o.reference = true;
        const image_rgb ref = draw(*m, o);
        o.reference = false;
        for (shading_mode sm : {shading_mode::phong, shading_mode::combined, shading_mode::adaptive, shading_mode::gouraud,
                                shading_mode::flat}) {
            o.shading = sm;
            const image_rgb img = draw(*m, o);
            if (sm == shading_mode::phong) {
                EXPECT_LE(compare(img, ref).max_abs, 2);
            }
        }
    }
}

// A point light inside the mesh (at the sphere's centre): the visible outside is lit from behind,
// so ambient only; lib and reference agree.
TEST(ShadeScenes, PointLightInsideTheMesh) {
    const host_mesh m = scene_mesh("sphere");
    scene_params p;
    scene_setup s;
    std::string err;
    ASSERT_TRUE(make_scene_setup(m, p, s, err)) << err;
    s.lights.count = 0;
    shade::light l;
    l.kind = shade::light_kind::point;
    l.vector = {q16_16::from_int(0), q16_16::from_int(0), q16_16::ratio(-31, 10)};  // the sphere's centre
    ASSERT_TRUE(s.lights.add(l));
    ASSERT_EQ(shade::prepare(s.lights, s.mat, s.st.position_frac_bits, s.lt), status::ok);
    image_rgb ref;
    ASSERT_TRUE(render_reference(s, ref, err)) << err;
    std::vector<rgb888> px(240 * 240, rgb888{0, 0, 0});
    std::vector<std::uint16_t> z(px.size(), 0xFFFF);
    framebuffer<rgb888> fb(px.data(), 240, 240);
    depth_buffer d(z.data(), 240, 240);
    vertex_caches vc(s.mesh.vertex_count);
    for (shading_mode sm : {shading_mode::phong, shading_mode::adaptive}) {
        mode_params mp;
        mp.mode = sm;
        d.clear();
        ASSERT_EQ(draw_mode(s, s.cfg, mp, fb, &d, vc), status::ok);
        image_rgb img(240, 240);
        for (std::size_t i = 0; i < px.size(); ++i) img.pixels[i] = px[i].to_rgb8();
        EXPECT_LE(compare(img, ref).max_abs, 2);
        EXPECT_EQ(img.at(120, 120), (rgb8{s.mat.ambient.r, s.mat.ambient.g, s.mat.ambient.b}));
    }
}

// Adaptive's accuracy targets on the standard scenes with one directional light, n = 32 (and with
// the standard point light as well, and with a local viewer instead: the frozen triangles of
// adaptive_freeze.hpp; and with the two fill lights: the 3x3 diffuse form), at 240x240, 320x240 and 480x320: adaptive 1 LSB within 2 LSB of the
// reference, adaptive 4 LSB within 5 (the bound: budget + 1 against phong, phong <= 1).
TEST(ShadeScenes, AdaptiveTargetsAgainstTheReference) {
    for (const char* name : {"sphere", "torus", "teapot", "bunny"}) {
        const host_mesh m = scene_mesh(name);
        for (const char* lights : {"dir      ", "dir+point", "dir local", "dir+fills"})
            for (const auto& [w, h] : {std::pair{240, 240}, std::pair{320, 240}, std::pair{480, 320}}) {
                const bool point = lights[4] == 'p', local = lights[4] == 'l', fills = lights[4] == 'f';
                render_options o;
                o.shininess = 32;
                o.point_light = point;
                o.local_viewer = local;
                o.fill_lights = fills ? max_fill_lights : 0;  // three directional lights: the 3x3 diffuse form
                o.width = w;
                o.height = h;
                o.reference = true;
                const image_rgb ref = draw(m, o);
                o.reference = false;
                o.shading = shading_mode::adaptive;
                o.budget_lsb = 1.0;
                const image_error e1 = compare(draw(m, o), ref);
                o.budget_lsb = 4.0;
                const image_error e4 = compare(draw(m, o), ref);
                std::printf("%-7s %s %dx%d adaptive 1 LSB: max %d mean %.4f | 4 LSB: max %d mean %.4f\n", name,
                            lights, w, h, e1.max_abs, e1.mean_abs, e4.max_abs, e4.mean_abs);
                EXPECT_LE(e1.max_abs, 2) << name;
                EXPECT_LE(e4.max_abs, 5) << name;
            }
    }
}

// The fill lights' scene (three directional lights) takes the 3x3 diffuse form: it fits 32 bits, and
// its error (printed for docs/shading.md) leaves most of a 1 LSB budget.
TEST(ShadeScenes, FillLightsFitTheLinearForm) {
    const host_mesh m = scene_mesh("bunny");
    scene_params p;
    p.point_light = false;
    p.fill_lights = max_fill_lights;
    scene_setup s;
    std::string err;
    ASSERT_TRUE(make_scene_setup(m, p, s, err)) << err;
    ASSERT_EQ(s.lt.dir_count, 3);
    EXPECT_TRUE(q3d::shade::linear_diffuse_fits(s.lt));
    const std::uint32_t e = q3d::shade::linear_diffuse_error_q8(s.lt);
    std::printf("fill lights: the 3x3 form's error is %u / 256 LSB\n", e);
    EXPECT_LT(e, 64u);
}
