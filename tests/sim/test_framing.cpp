// tests/sim/test_framing.cpp - the viewer's camera: the same image at any file unit (1e-6 .. 1e6),
// planar meshes visible in the default view, --cull auto, and a blank frame explained, never silent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "mesh_io/closed.hpp"
#include "mesh_io/fit.hpp"
#include "render/blank.hpp"
#include "render/principal.hpp"
#include "render/render.hpp"
#include "scenes/scene_builders.hpp"
#include "scenes/scenes.hpp"

namespace {

using namespace q3d::sim;

host_mesh fitted(const raw_mesh& raw, std::vector<std::string>* warnings = nullptr) {
    host_mesh m;
    std::vector<std::string> w;
    std::string err;
    EXPECT_TRUE(fit_mesh(raw, "test", m, w, err)) << err;
    if (warnings) *warnings = w;
    return m;
}

render_options mesh_view(int size) {
    render_options o;
    o.width = o.height = size;
    o.camera.framed = true;
    o.camera.yaw = default_mesh_yaw;
    o.camera.pitch = default_mesh_pitch;
    return o;
}

image_rgb rendered(const host_mesh& m, const render_options& o) {
    image_rgb img;
    std::string err;
    EXPECT_TRUE(render(m, o, img, err)) << err;
    return img;
}

// A unit square in the plane `axis` = 0, wound counter-clockwise seen from +axis (or clockwise).
raw_mesh square(int axis, bool clockwise = false) {
    raw_mesh r;
    const double c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& uv : c) {
        raw_vec3 p;
        double* v[3] = {&p.x, &p.y, &p.z};
        *v[(axis + 1) % 3] = uv[0];
        *v[(axis + 2) % 3] = uv[1];
        r.positions.push_back(p);
    }
    r.triangles = clockwise ? std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2} : std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3};
    return r;
}

TEST(SimFraming, SameImageAtEveryUnit) {
    const raw_mesh torus = build_torus();
    const render_options o = mesh_view(96);
    std::vector<std::string> unit_warnings;  // the torus's seam vertices are merged: at every scale alike
    const image_rgb unit = rendered(fitted(torus, &unit_warnings), o);
    for (int e = -6; e <= 6; ++e) {
        double s = 1;
        for (int i = 0; i < (e < 0 ? -e : e); ++i) s = e < 0 ? s / 10 : s * 10;
        raw_mesh scaled = torus;
        for (raw_vec3& p : scaled.positions) p = {p.x * s, p.y * s, p.z * s};
        std::vector<std::string> warnings;
        const image_rgb img = rendered(fitted(scaled, &warnings), o);
        EXPECT_EQ(warnings, unit_warnings) << "scale 1e" << e;
        ASSERT_EQ(img.pixels.size(), unit.pixels.size());
        int max_diff = 0;
        std::size_t coverage_diff = 0;
        for (std::size_t i = 0; i < img.pixels.size(); ++i) {
            const q3d::rgb8 a = img.pixels[i], b = unit.pixels[i];
            max_diff = std::max({max_diff, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            coverage_diff += ((a.r | a.g | a.b) != 0) != ((b.r | b.g | b.b) != 0);
        }
        EXPECT_LE(max_diff, 1) << "scale 1e" << e;
        EXPECT_EQ(coverage_diff, 0u) << "scale 1e" << e;
    }
}

TEST(SimFraming, TheStoredScaleSaysWhereItLosesPrecision) {
    raw_mesh tiny = build_torus();
    for (raw_vec3& p : tiny.positions) p = {p.x * 1e-6, p.y * 1e-6, p.z * 1e-6};
    EXPECT_NE(fitted(tiny).scale_note.find("below q16_16's step"), std::string::npos);
    EXPECT_TRUE(fitted(build_torus()).scale_note.empty());
}

TEST(SimFraming, PlanarMeshesInEveryAxisPlaneAreVisibleByDefault) {
    for (int axis = 0; axis < 3; ++axis) {
        for (bool clockwise : {false, true}) {
            const host_mesh m = fitted(square(axis, clockwise));
            EXPECT_FALSE(is_closed(m));
            render_options o = mesh_view(64);
            o.cull_back = false;  // what --cull auto picks for an open mesh
            o.two_sided = true;
            const std::size_t drawn = drawn_pixels(rendered(m, o));
            EXPECT_GT(drawn, 64u * 64u / 10) << "axis " << axis << (clockwise ? " clockwise" : "");
        }
    }
}

TEST(SimFraming, TwoSidedLightingLightsTheBackLikeTheFront) {
    render_options o = mesh_view(48);
    o.camera.yaw = 0;
    o.camera.pitch = 0;
    o.cull_back = false;
    o.two_sided = true;
    o.point_light = false;
    o.shading = shading_mode::phong;
    const image_rgb front = rendered(fitted(square(2)), o), back = rendered(fitted(square(2, true)), o);
    EXPECT_EQ(front.pixels.size(), back.pixels.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < front.pixels.size(); ++i)
        differ += front.pixels[i].r != back.pixels[i].r || front.pixels[i].g != back.pixels[i].g;
    EXPECT_EQ(differ, 0u);
    o.two_sided = false;  // one-sided: the back gets the ambient term only, darker
    const image_rgb dark = rendered(fitted(square(2, true)), o);
    EXPECT_LT(dark.pixels[24 * 48 + 24].r, front.pixels[24 * 48 + 24].r);
}

TEST(SimFraming, ClosedMeshes) {
    for (const char* name : {"cube", "sphere", "torus", "bunny"}) {
        host_mesh m;
        std::string err;
        ASSERT_TRUE(make_scene_mesh(name, 1, m, err)) << err;
        EXPECT_TRUE(is_closed(m)) << name;
    }
    EXPECT_FALSE(is_closed(fitted(square(1))));
}

frame_census census(const host_mesh& m, const render_options& o) {
    frame_census c;
    std::string err;
    EXPECT_TRUE(census_of(m, o, c, err)) << err;
    return c;
}

TEST(SimFraming, BlankFramesSayWhy) {
    render_options head_on = mesh_view(64);
    head_on.camera.yaw = 0;
    head_on.camera.pitch = 0;
    // Edge-on: a square in the x = 0 plane seen along -z.
    const host_mesh side = fitted(square(0));
    const image_rgb edge = rendered(side, head_on);
    EXPECT_TRUE(looks_blank(drawn_pixels(edge), edge.pixels.size()));
    const std::string why = blank_warning("edge.png", side, head_on, edge);
    EXPECT_NE(why.find("2 seen edge-on"), std::string::npos) << why;
    EXPECT_NE(why.find("--yaw"), std::string::npos) << why;
    // All culled: a clockwise square facing the camera with back-face culling.
    const host_mesh flipped = fitted(square(2, true));
    const image_rgb culled = rendered(flipped, head_on);
    const std::string culled_why = blank_warning("culled.png", flipped, head_on, culled);
    EXPECT_NE(culled_why.find("2 back faces culled"), std::string::npos) << culled_why;
    EXPECT_NE(culled_why.find("--cull none"), std::string::npos) << culled_why;
    // Degenerate: every corner on one line (the fit refuses such files; a mesh can still hold them).
    host_mesh line;
    line.positions = {0, 0, 0, 8192, 8192, 0, 16384, 16384, 0, -16384, -16384, 0};
    line.normals = {0, 0, 16384, 0, 0, 16384, 0, 0, 16384, 0, 0, 16384};
    line.indices = {0, 1, 2, 0, 2, 3};
    const frame_census c = census(line, head_on);
    EXPECT_EQ(c.degenerate, 2u);
    EXPECT_NE(blank_message("line.png", 0, c).find("no triangle with area"), std::string::npos);
    // A frame with pixels is not blank, and says nothing.
    const image_rgb fine = rendered(fitted(square(2)), head_on);
    EXPECT_TRUE(blank_warning("fine.png", fitted(square(2)), head_on, fine).empty());
}

} // namespace

namespace {

// A 2 x 2 x 0.02 plate (a closed box) whose thin axis is `n` (unit).
raw_mesh plate(const double n[3]) {
    double u[3] = {-n[1], n[0], 0};  // a unit vector across n
    double len = std::hypot(u[0], u[1]);
    if (len < 1e-9) {
        u[0] = 1;
        u[1] = 0;
        len = 1;
    }
    for (double& x : u) x /= len;
    const double v[3] = {n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
    raw_mesh r;
    for (int i = 0; i < 8; ++i) {
        const double a = i & 1 ? 1 : -1, b = i & 2 ? 1 : -1, c = i & 4 ? 0.01 : -0.01;
        r.positions.push_back(
            {a * u[0] + b * v[0] + c * n[0], a * u[1] + b * v[1] + c * n[1], a * u[2] + b * v[2] + c * n[2]});
    }
    // The box's faces, counter-clockwise from outside (u, v, n right-handed).
    r.triangles = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                   2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
    return r;
}

} // namespace

TEST(SimFraming, ThinMeshesAreSeenFaceOnInEveryOrientation) {
    render_options o = mesh_view(64);
    std::size_t fewest_plain = 64 * 64, fewest_faced = 64 * 64;
    for (int i = 0; i < 24; ++i)
        for (int j = 0; j <= 12; ++j) {
            const double az = i * M_PI / 12, el = (j - 6) * M_PI / 12;
            const double n[3] = {std::cos(el) * std::cos(az), std::sin(el), std::cos(el) * std::sin(az)};
            const host_mesh m = fitted(plate(n));
            o.camera.face_thin = false;
            fewest_plain = std::min(fewest_plain, drawn_pixels(rendered(m, o)));
            o.camera.face_thin = true;
            fewest_faced = std::min(fewest_faced, drawn_pixels(rendered(m, o)));
        }
    EXPECT_LT(fewest_plain, 64u * 64u / 10);  // some orientation is (nearly) edge-on in the plain view
    EXPECT_GT(fewest_faced, 64u * 64u / 4);   // face-on: a quarter of the frame or more, always
}

TEST(SimFraming, StandardScenesAreNotThin) {
    for (const std::string& s : {"teapot", "bunny", "cube", "sphere", "torus", "icosphere"}) {
        host_mesh m;
        std::string err;
        ASSERT_TRUE(make_scene_mesh(s, 1, m, err)) << err;
        EXPECT_FALSE(is_thin(principal_axes_of(m.view()))) << s;
    }
}

TEST(SimFraming, AFarModelIsSmallerThanAPixelNotEdgeOn) {
    host_mesh teapot;
    std::string err;
    ASSERT_TRUE(make_scene_mesh("teapot", 1, teapot, err)) << err;
    render_options far = mesh_view(240);
    far.camera.distance = 1000;
    const image_rgb img = rendered(teapot, far);
    const std::string why = blank_warning("far.png", teapot, far, img);
    EXPECT_NE(why.find("smaller than a pixel"), std::string::npos) << why;
    EXPECT_EQ(why.find("edge-on"), std::string::npos) << why;
}

TEST(SimFraming, AFrameUnderOnePercentWarnsWithTheCause) {
    render_options o = mesh_view(240);
    o.camera.distance = 60;  // the bunny about 1/20 of the frame across: some pixels, under 1 %
    host_mesh bunny;
    std::string err;
    ASSERT_TRUE(make_scene_mesh("bunny", 1, bunny, err)) << err;
    const image_rgb img = rendered(bunny, o);
    const std::size_t drawn = drawn_pixels(img);
    ASSERT_GT(drawn, 4u);
    ASSERT_LT(drawn * 100, img.pixels.size());
    const std::string why = blank_warning("small.png", bunny, o, img);
    EXPECT_NE(why.find("under 1 %"), std::string::npos) << why;
    EXPECT_NE(why.find("of 3674 triangles"), std::string::npos) << why;
    EXPECT_NE(why.find("smaller than a pixel"), std::string::npos) << why;
}
