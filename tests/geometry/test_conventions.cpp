// Each convention stated at the top of q3d/q3d.hpp, checked end to end through the public API: mesh ->
// make_transform -> draw_indexed -> rasterizer -> spans.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "geo_support.hpp"
#include "q3d/q3d.hpp"

using namespace q3d;
using namespace geo_test;

namespace {

constexpr int W = 64, H = 48;

// A mesh of the given object-space points (units), stored as q2_14 with scale s.
struct scene {
    std::vector<std::int16_t> pos;
    std::vector<std::uint16_t> idx;
    mesh m{};
    scene(std::vector<double> pts, std::vector<std::uint16_t> tris, double s) : idx(std::move(tris)) {
        for (double p : pts) pos.push_back(static_cast<std::int16_t>(std::lround(p / s * 16384.0)));
        m.positions = pos.data();
        m.indices = idx.data();
        m.vertex_count = static_cast<std::uint32_t>(pos.size() / 3);
        m.triangle_count = static_cast<std::uint32_t>(idx.size() / 3);
        m.scale = q16(s);
    }
};

mat4 camera_at_origin() {  // looking down -Z, +Y up: the identity
    mat4 v{};
    EXPECT_EQ(look_at(v3(0, 0, 0), v3(0, 0, -1), v3(0, 1, 0), v), status::ok);
    return v;
}

mat4 perspective_90() {
    mat4 p{};
    EXPECT_EQ(perspective(degrees(90), q16_16::ratio(W, H), q16_16::from_int(1), q16_16::from_int(100), p), status::ok);
    return p;
}

span_sink draw(const scene& s, const mat4& view, const mat4& proj, cull_mode cull, const mat4& model = identity4(),
               int sub_bits = 4) {
    const draw_transform xf = make_transform(s.m, model, view, proj);
    span_sink sink(W, H);
    const status st = draw_indexed<0>(
        s.m, make_config(W, H, cull, sub_bits),
        [&](std::uint32_t i) {
            clip_vertex<0> v{};
            v.pos = transform_vertex(xf.mvp, s.m, i);
            return v;
        },
        accept_all{}, sink);
    EXPECT_EQ(st, status::ok);
    return sink;
}

screen_vertex<0> screen_of(double x, double y, double z, const mat4& view, const mat4& proj) {
    const scene s({x, y, z}, {}, 128.0);
    const draw_transform xf = make_transform(s.m, identity4(), view, proj);
    clip_vertex<0> c{};
    c.pos = transform_vertex(xf.mvp, s.m, 0);
    screen_vertex<0> out{};
    EXPECT_TRUE(project_vertex(c, viewport{0, 0, W, H}, 4, out));
    return out;
}

} // namespace

TEST(Conventions, RightHandedCameraLooksDownMinusZ) {
    const mat4 v = camera_at_origin(), p = perspective_90();
    const scene ahead({-1, -1, -5, 1, -1, -5, 0, 1, -5}, {0, 1, 2}, 8.0);
    const scene behind({-1, -1, 5, 1, -1, 5, 0, 1, 5}, {0, 1, 2}, 8.0);
    EXPECT_GT(draw(ahead, v, p, cull_mode::none).covered(), 20);  // negative view z: in front
    EXPECT_EQ(draw(behind, v, p, cull_mode::none).covered(), 0);  // positive view z: behind the camera
}

TEST(Conventions, YUpIsScreenUpAndXRightIsScreenRight) {
    const mat4 v = camera_at_origin(), p = perspective_90();
    const screen_vertex<0> centre = screen_of(0, 0, -5, v, p);
    EXPECT_EQ(centre.x, W / 2 * 16);  // the view axis hits the viewport centre
    EXPECT_EQ(centre.y, H / 2 * 16);
    EXPECT_LT(screen_of(0, 1, -5, v, p).y, centre.y);   // +Y up -> smaller screen y
    EXPECT_GT(screen_of(1, 0, -5, v, p).x, centre.x);   // +X right -> larger screen x
}

TEST(Conventions, CounterClockwiseFrontFacesSurviveBackFaceCulling) {
    const mat4 v = camera_at_origin(), p = perspective_90();
    const scene ccw({-1, -1, -5, 1, -1, -5, 0, 1, -5}, {0, 1, 2}, 8.0);  // CCW as the camera sees it
    const scene cw({-1, -1, -5, 1, -1, -5, 0, 1, -5}, {0, 2, 1}, 8.0);
    const long full = draw(ccw, v, p, cull_mode::none).covered();
    EXPECT_GT(full, 20);
    EXPECT_EQ(draw(ccw, v, p, cull_mode::back).covered(), full);
    EXPECT_EQ(draw(cw, v, p, cull_mode::back).covered(), 0);
    EXPECT_EQ(draw(ccw, v, p, cull_mode::front).covered(), 0);
    EXPECT_EQ(draw(cw, v, p, cull_mode::front).covered(), full);
    EXPECT_EQ(draw(cw, v, p, cull_mode::none).covered(), full);
}

TEST(Conventions, PixelCentresAtHalfAndTopLeftOrigin) {
    // An orthographic box mapping world x to screen x and world y to minus screen y, 1 unit = 1 pixel.
    mat4 o{};
    ASSERT_EQ(orthographic(q16_16::from_int(0), q16_16::from_int(W), q16_16::from_int(-H), q16_16::from_int(0),
                           q16_16::from_int(1), q16_16::from_int(10), o),
              status::ok);
    const mat4 v = camera_at_origin();
    // A small triangle around the centre (10.5, 7.5) of pixel (10, 7) covers exactly that pixel ...
    const scene at_centre({10.3, -7.3, -5, 10.3, -7.7, -5, 10.75, -7.5, -5}, {0, 1, 2}, 64.0);
    const span_sink a = draw(at_centre, v, o, cull_mode::none);
    EXPECT_EQ(a.covered(), 1);
    EXPECT_EQ(a.at(10, 7), 1);
    // ... and one around the pixel corner (10, 7) covers none.
    const scene at_corner({9.8, -6.8, -5, 9.8, -7.2, -5, 10.25, -7.0, -5}, {0, 1, 2}, 64.0);
    EXPECT_EQ(draw(at_corner, v, o, cull_mode::none).covered(), 0);
    // The top-left rule: a pixel-aligned 8x8 square of two triangles covers each of its 64 pixels once,
    // with every subpixel setting.
    const scene square({4, -2, -5, 4, -10, -5, 12, -10, -5, 12, -2, -5}, {0, 1, 2, 0, 2, 3}, 64.0);
    for (int sub = 4; sub <= 8; ++sub) {
        const span_sink s = draw(square, v, o, cull_mode::none, identity4(), sub);
        EXPECT_EQ(s.covered(), 64);
        EXPECT_EQ(s.max_count(), 1);
        EXPECT_EQ(s.at(4, 2), 1);
        EXPECT_EQ(s.at(11, 9), 1);
        EXPECT_EQ(s.at(12, 9), 0);
    }
}

TEST(Conventions, DepthZeroAtNearAnd65535AtFar) {
    const mat4 v = camera_at_origin(), p = perspective_90();
    EXPECT_EQ(screen_of(0.5, 0.5, -1, v, p).z, 0);
    EXPECT_EQ(screen_of(0.5, 0.5, -100, v, p).z, 65535);
    EXPECT_LT(screen_of(0, 0, -2, v, p).z, screen_of(0, 0, -3, v, p).z);  // smaller is nearer
}

TEST(Conventions, ColumnVectorsComposeRightToLeft) {
    // model moves the object 5 units down -Z; the camera sits at +5 looking at the origin: the object
    // ends 10 units in front. model_view = view * model, so the model translation is applied first.
    mat4 view{};
    ASSERT_EQ(look_at(v3(0, 0, 5), v3(0, 0, 0), v3(0, 1, 0), view), status::ok);
    const scene s({0, 0, 0}, {}, 2.0);
    const draw_transform xf = make_transform(s.m, translation_matrix(v3(0, 0, -5)), view, perspective_90());
    const vec4_16 p = transform_point(xf.model_view, s.m.positions);
    EXPECT_EQ(p.z.raw(), -10 * 65536);
    const vec4_16 c = transform_point(xf.mvp, s.m.positions);
    EXPECT_EQ(c.w.raw(), 10 * 65536);  // W = distance in front of the camera
}

TEST(Conventions, BinaryAnglesWrapLikeAngles) {
    EXPECT_EQ(degrees(360), 0);
    EXPECT_EQ(static_cast<binary_angle>(degrees(270) + degrees(180)), degrees(90));
}
