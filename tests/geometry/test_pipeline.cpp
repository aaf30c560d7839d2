// The draw loop: clipping against near/far/guard band compared with a double coverage reference,
// culling, degenerate input, errors, hooks, the vertex cache and band clipping. Every span goes through
// a sink that fails on any span outside the clip rectangle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "geo_seed.hpp"
#include "geo_support.hpp"
#include "q3d/geometry/pipeline.hpp"
#include "test_scene.hpp"

using namespace q3d;
using namespace geo_test;

namespace {

struct drawn {
    status st;
    long mismatches;
    long ref_covered;
    long covered;
    long spans;
};

drawn draw_one(const clip_vertex<1>& a, const clip_vertex<1>& b, const clip_vertex<1>& c,
               cull_mode cull = cull_mode::none, int sub_bits = 4, bool compare = true) {
    const std::vector<clip_vertex<1>> verts = {a, b, c};
    const std::vector<std::uint16_t> idx = {0, 1, 2};
    const draw_config cfg = make_config(W, H, cull, sub_bits);
    span_sink sink(W, H);
    const status st = draw_clip_triangles<1>(verts, idx, cfg, sink);
    const dtri t = to_dtri(verts.data());
    long ref = 0;
    const long mis = compare ? coverage_mismatches(sink, t, viewport{0, 0, W, H}, cfg.raster.clip, 0.1, &ref) : 0;
    return {st, mis, ref, sink.covered(), sink.spans};
}

} // namespace

TEST(GeometryPipeline, InFrontMatchesReference) {
    const drawn d = draw_one(view_point(-1, -1, -4), view_point(1, -1, -4), view_point(0, 1, -4));
    EXPECT_EQ(d.st, status::ok);
    EXPECT_GT(d.ref_covered, 100);
    EXPECT_EQ(d.mismatches, 0);
}

TEST(GeometryPipeline, OneVertexBehindCameraIsClippedNotDropped) {
    const drawn d = draw_one(view_point(-1, -0.5, -3), view_point(1, -0.5, -3), view_point(0, -0.5, 2));
    EXPECT_EQ(d.st, status::ok);
    EXPECT_GT(d.ref_covered, 100);
    EXPECT_EQ(d.covered, d.ref_covered);
    EXPECT_EQ(d.mismatches, 0);
}

TEST(GeometryPipeline, TwoVerticesBehindCameraIsClippedNotDropped) {
    const drawn d = draw_one(view_point(0.5, -0.6, -2), view_point(2, -0.5, 3), view_point(-2, -0.5, 4));
    EXPECT_EQ(d.st, status::ok);
    EXPECT_GT(d.ref_covered, 50);
    EXPECT_EQ(d.mismatches, 0);
}

TEST(GeometryPipeline, EntirelyBehindDrawsNothing) {
    const drawn d = draw_one(view_point(-1, -1, 1), view_point(1, -1, 2), view_point(0, 1, 3));
    EXPECT_EQ(d.st, status::ok);
    EXPECT_EQ(d.spans, 0);
}

TEST(GeometryPipeline, BeyondFarDrawsNothing) {
    const drawn d = draw_one(view_point(-1, -1, -31), view_point(1, -1, -40), view_point(0, 1, -35));
    EXPECT_EQ(d.st, status::ok);
    EXPECT_EQ(d.spans, 0);
}

TEST(GeometryPipeline, VertexExactlyOnNearPlane) {
    // z_view = -near gives clip Z = 0 exactly (B + A * -near = 0): on the plane is inside.
    clip_vertex<1> on = view_point(0, 0.2, -near_d);
    on.pos.z = q16_16::from_raw(0);
    const drawn d = draw_one(view_point(-1, -1, -3), view_point(1, -1, -3), on);
    EXPECT_EQ(d.st, status::ok);
    EXPECT_GT(d.ref_covered, 100);
    EXPECT_EQ(d.mismatches, 0);
}

TEST(GeometryPipeline, TriangleInsideTheNearPlane) {
    // All three vertices on Z = 0: a triangle lying in the near plane is still visible (depth 0).
    clip_vertex<1> a = view_point(-0.4, -0.3, -near_d), b = view_point(0.4, -0.3, -near_d),
                   c = view_point(0, 0.3, -near_d);
    a.pos.z = b.pos.z = c.pos.z = q16_16::from_raw(0);
    const drawn d = draw_one(a, b, c);
    EXPECT_EQ(d.st, status::ok);
    EXPECT_GT(d.ref_covered, 50);
    EXPECT_EQ(d.mismatches, 0);
}

TEST(GeometryPipeline, EdgeOnNearPlaneWithApexBehindDrawsNothing) {
    clip_vertex<1> a = view_point(-1, -0.3, -near_d), b = view_point(1, -0.3, -near_d);
    a.pos.z = b.pos.z = q16_16::from_raw(0);
    const drawn d = draw_one(a, b, view_point(0, 0.5, 2));
    EXPECT_EQ(d.st, status::ok);
    EXPECT_EQ(d.covered, 0);
}

TEST(GeometryPipeline, HugeTrianglesStayInRange) {
    // Vertices near the q16_16 limit in clip space, far outside any guard band, every sub_bits setting.
    for (int sub = 4; sub <= 8; ++sub) {
        const double big = 30000.0;
        const drawn d = draw_one(clip_vertex<1>{v4(-big, -big, 0.5, 1), {0}}, clip_vertex<1>{v4(big, -big, 0.5, 1), {0}},
                                 clip_vertex<1>{v4(0, big, 0.5, 1), {0}}, cull_mode::none, sub);
        EXPECT_EQ(d.st, status::ok) << "sub_bits " << sub;
        EXPECT_EQ(d.covered, W * H) << "sub_bits " << sub;
        EXPECT_EQ(d.mismatches, 0);
        // A huge sliver whose visible part is a thin band.
        const drawn s = draw_one(clip_vertex<1>{v4(-big, -0.1, 0.5, 1), {0}}, clip_vertex<1>{v4(big, -0.05, 0.5, 1), {0}},
                                 clip_vertex<1>{v4(big, 0.2, 0.5, 1), {0}}, cull_mode::none, sub);
        EXPECT_EQ(s.st, status::ok);
        EXPECT_EQ(s.mismatches, 0);
    }
}

TEST(GeometryPipeline, RandomTrianglesAroundTheCamera) {
    const std::uint32_t seed = geo_test::seed("GeometryPipeline.RandomTrianglesAroundTheCamera");
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> xy(-12.0, 12.0), z(-35.0, 8.0), small(-1.0, 1.0);
    long drawn_n = 0, total_mis = 0;
    for (int i = 0; i < 2000; ++i) {
        clip_vertex<1> p[3];
        const bool near_scale = (i % 3) == 0;  // a third near the camera and the near plane
        for (auto& v : p) v = near_scale ? view_point(small(rng), small(rng), small(rng) - 0.5) : view_point(xy(rng), xy(rng), z(rng));
        const drawn d = draw_one(p[0], p[1], p[2]);
        ASSERT_EQ(d.st, status::ok) << "triangle " << i << " seed " << seed;
        drawn_n += d.covered > 0;
        total_mis += d.mismatches;
        if (d.mismatches != 0) {
            ADD_FAILURE() << "triangle " << i << " seed " << seed;
            for (auto& v : p)
                std::printf("  clip %.6f %.6f %.6f %.6f\n", to_d(v.pos.x), to_d(v.pos.y), to_d(v.pos.z), to_d(v.pos.w));
        }
    }
    EXPECT_EQ(total_mis, 0);
    EXPECT_GT(drawn_n, 50);
}

TEST(GeometryPipeline, DegenerateAndRepeatedVertices) {
    const clip_vertex<1> a = view_point(-1, -1, -4), b = view_point(1, 1, -4), c = view_point(0.5, 0.5, -4);
    EXPECT_EQ(draw_one(a, a, b).covered, 0);
    EXPECT_EQ(draw_one(a, a, a).covered, 0);
    EXPECT_EQ(draw_one(a, b, c).covered, 0);  // collinear on screen
    const drawn behind = draw_one(view_point(0, 0, 2), view_point(0, 0, 2), view_point(1, 0, -3));
    EXPECT_EQ(behind.st, status::ok);
    EXPECT_EQ(behind.covered, 0);
}

TEST(GeometryPipeline, CullingOfClippedPolygonsFollowsScreenOrientation) {
    // Counter-clockwise seen from the camera (+x right, +y up, looking down -z).
    const clip_vertex<1> a = view_point(-1, -0.5, -3), b = view_point(1, -0.5, -3), c = view_point(0, -0.5, 2);
    const long full = draw_one(a, b, c, cull_mode::none).covered;
    ASSERT_GT(full, 0);
    // Which orientation is this on screen? Its floor is below the camera, drawn with b right of a.
    const drawn back = draw_one(a, b, c, cull_mode::back, 4, false), front = draw_one(a, b, c, cull_mode::front, 4, false);
    EXPECT_EQ(back.covered + front.covered, full);
    EXPECT_TRUE(back.covered == 0 || front.covered == 0);
    const drawn rback = draw_one(a, c, b, cull_mode::back, 4, false), rfront = draw_one(a, c, b, cull_mode::front, 4, false);
    EXPECT_EQ(rback.covered, front.covered);
    EXPECT_EQ(rfront.covered, back.covered);
}

TEST(GeometryPipeline, CacheGivesTheSameResultWithFewerVertexCalls) {
    std::vector<clip_vertex<1>> verts = {view_point(-1, -1, -4), view_point(1, -1, -4), view_point(1, 1, -4),
                                         view_point(-1, 1, -4), view_point(0, 0, 3)};
    std::vector<std::uint16_t> idx = {0, 1, 2, 0, 2, 3, 0, 1, 4, 2, 3, 4};
    mesh m{};
    m.indices = idx.data();
    m.vertex_count = 5;
    m.triangle_count = 4;
    const draw_config cfg = make_config(W, H);
    span_sink a(W, H), b(W, H);
    int calls_a = 0, calls_b = 0;
    std::vector<clip_vertex<1>> cache(5);
    ASSERT_EQ(draw_indexed<1>(m, cfg, [&](std::uint32_t i) { ++calls_a; return verts[i]; }, accept_all{}, a),
              status::ok);
    ASSERT_EQ(draw_indexed<1>(m, cfg, [&](std::uint32_t i) { ++calls_b; return verts[i]; }, accept_all{}, b,
                              cache.data()),
              status::ok);
    EXPECT_EQ(a.count, b.count);
    EXPECT_EQ(calls_a, 12);
    EXPECT_EQ(calls_b, 5);
}

TEST(GeometryPipeline, TriangleHookSeesIndicesAndCanSkip) {
    std::vector<clip_vertex<1>> verts = {view_point(-1, -1, -4), view_point(1, -1, -4), view_point(1, 1, -4),
                                         view_point(-1, 1, -4), view_point(0, 0, 5), view_point(1, 0, 6)};
    std::vector<std::uint16_t> idx = {0, 1, 2, 0, 2, 3, 4, 5, 4};  // the last one is entirely behind
    mesh m{};
    m.indices = idx.data();
    m.vertex_count = 6;
    m.triangle_count = 3;
    const draw_config cfg = make_config(W, H);
    std::vector<std::uint32_t> seen;
    span_sink sink(W, H);
    const auto hook = [&](std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, const clip_vertex<1>* v) {
        seen.insert(seen.end(), {i0, i1, i2});
        EXPECT_EQ(v[1].pos, verts[i1].pos);
        return i0 == 0 && i1 == 1;  // draw only the first
    };
    ASSERT_EQ(draw_indexed<1>(m, cfg, [&](std::uint32_t i) { return verts[i]; }, hook, sink), status::ok);
    EXPECT_EQ(seen, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));  // trivially rejected: no call
    span_sink only_first(W, H);
    const std::vector<clip_vertex<1>> first = {verts[0], verts[1], verts[2]};
    ASSERT_EQ(draw_clip_triangles<1>(first, {0, 1, 2}, cfg, only_first), status::ok);
    EXPECT_EQ(sink.count, only_first.count);
}

TEST(GeometryPipeline, BandsCoverTheFrameExactlyOnce) {
    std::vector<clip_vertex<1>> verts = {view_point(-3, -2, -4), view_point(3, -1, -6), view_point(0, 3, 2),
                                         view_point(-2, 2, -5)};
    std::vector<std::uint16_t> idx = {0, 1, 2, 0, 2, 3};
    span_sink full(W, H);
    ASSERT_EQ(draw_clip_triangles<1>(verts, idx, make_config(W, H), full), status::ok);
    for (int band : {1, 3, 8, 16, 48}) {
        std::vector<int> sum(static_cast<size_t>(W * H), 0);
        for (int y0 = 0; y0 < H; y0 += band) {
            draw_config cfg = make_config(W, H);
            cfg.raster.clip = rect{0, y0, W, y0 + band < H ? y0 + band : H};
            span_sink part(W, H, cfg.raster.clip);
            ASSERT_EQ(draw_clip_triangles<1>(verts, idx, cfg, part), status::ok);
            for (size_t i = 0; i < sum.size(); ++i) sum[i] += part.count[i];
        }
        EXPECT_EQ(sum, full.count) << "band height " << band;
    }
}

TEST(GeometryPipeline, ViewportOffsetLimitsDrawing) {
    // A 20x10 viewport at (30, 20) inside a 64x48 frame: a full-screen triangle fills exactly it.
    std::vector<clip_vertex<1>> verts = {{v4(-3, -3, 0.5, 1), {0}}, {v4(3, -3, 0.5, 1), {0}}, {v4(0, 3, 0.5, 1), {0}}};
    draw_config cfg = make_config(W, H);
    cfg.viewport_x = 30;
    cfg.viewport_y = 20;
    cfg.width = 20;
    cfg.height = 10;
    span_sink sink(W, H, rect{30, 20, 50, 30});
    ASSERT_EQ(draw_clip_triangles<1>(verts, {0, 1, 2}, cfg, sink), status::ok);
    EXPECT_EQ(sink.covered(), 200);
}

TEST(GeometryPipeline, BadInputIsAStatusAndDrawsNothing) {
    std::vector<clip_vertex<1>> verts = {view_point(-1, -1, -4), view_point(1, -1, -4), view_point(0, 1, -4)};
    span_sink sink(W, H);
    EXPECT_EQ(draw_clip_triangles<1>(verts, {0, 1, 3}, make_config(W, H), sink), status::bad_argument);
    mesh m{};
    m.triangle_count = 1;
    m.vertex_count = 3;
    EXPECT_EQ(draw_indexed<1>(m, make_config(W, H), [&](std::uint32_t i) { return verts[i]; }, accept_all{}, sink),
              status::bad_argument);
    draw_config cfg = make_config(W, H);
    cfg.width = 0;
    EXPECT_EQ(draw_clip_triangles<1>(verts, {0, 1, 2}, cfg, sink), status::bad_argument);
    cfg = make_config(W, H, cull_mode::none, 3);
    EXPECT_EQ(draw_clip_triangles<1>(verts, {0, 1, 2}, cfg, sink), status::bad_argument);
    cfg = make_config(9000, 100);
    EXPECT_EQ(draw_clip_triangles<1>(verts, {0, 1, 2}, cfg, sink), status::viewport_too_large);
    cfg = make_config(W, H);
    cfg.viewport_x = 8150;  // the viewport itself leaves the rasterizer's range
    EXPECT_EQ(draw_clip_triangles<1>(verts, {0, 1, 2}, cfg, sink), status::viewport_too_large);
    EXPECT_EQ(sink.spans, 0);
    // Empty meshes are fine.
    mesh empty{};
    EXPECT_EQ(draw_indexed<1>(empty, make_config(W, H), [&](std::uint32_t i) { return verts[i]; }, accept_all{}, sink),
              status::ok);
}

TEST(GeometryPipeline, MaximumViewportEverySubpixelSetting) {
    for (int sub = 4; sub <= 8; ++sub) {
        const int r = max_coord_range(sub);
        const int w = r, h = 2;  // as wide as allowed; two rows keep the test fast
        std::vector<clip_vertex<1>> verts = {{v4(-20000, -20000, 0.5, 1), {0}}, {v4(20000, -20000, 0.5, 1), {0}},
                                             {v4(0, 20000, 0.5, 1), {0}}};
        span_sink sink(w, h);
        ASSERT_EQ(draw_clip_triangles<1>(verts, {0, 1, 2}, make_config(w, h, cull_mode::none, sub), sink), status::ok)
            << "sub_bits " << sub;
        EXPECT_EQ(sink.covered(), long(w) * h) << "sub_bits " << sub;
        EXPECT_EQ(draw_clip_triangles<1>(verts, {0, 1, 2}, make_config(w + 1, h, cull_mode::none, sub), sink),
                  status::viewport_too_large);
    }
}
