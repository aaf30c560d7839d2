// Geometry once per vertex (frame_vertex.hpp) and banded frames (band_frame.hpp): the same spans, in
// the same order, as today's loop, for every band height; the per-vertex outcode and the split
// multiply against their generic forms.
#include <gtest/gtest.h>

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

// Paints every span into an image (later spans overwrite earlier ones, so the order matters) with a
// value that depends on the span's start values and the triangle the hook saw last.
struct painter {
    int width;
    std::vector<std::uint32_t>* image;
    const std::uint32_t* triangle_id;
    void operator()(const span<1>& s) const {
        for (int x = s.x0; x < s.x1; ++x)
            (*image)[static_cast<std::size_t>(s.y * width + x)] =
                *triangle_id * 2654435761u ^ s.z ^ static_cast<std::uint32_t>(s.v[0]) * 40503u ^
                static_cast<std::uint32_t>(x - s.x0) * static_cast<std::uint32_t>(s.dv[0]);
    }
};

// A random soup of triangles around and behind the camera: some cut by the near plane, some past the
// guard band, some back-facing, many overlapping.
struct soup {
    std::vector<clip_vertex<1>> verts;
    std::vector<std::uint16_t> idx;
    mesh m{};
    explicit soup(std::uint32_t seed, int triangles) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> xy(-3, 3), z(-12, 1.5);
        for (int i = 0; i < triangles * 3 / 2; ++i)
            verts.push_back(view_point(xy(rng), xy(rng), z(rng), static_cast<std::int32_t>(rng() % 60000) - 30000));
        for (int t = 0; t < triangles; ++t)
            for (int k = 0; k < 3; ++k) idx.push_back(static_cast<std::uint16_t>(rng() % verts.size()));
        m.indices = idx.data();
        m.vertex_count = static_cast<std::uint32_t>(verts.size());
        m.triangle_count = static_cast<std::uint32_t>(triangles);
    }
};

enum class path { per_corner, frame_vertices, bands };

// The soup drawn into an image; for bands, band by band with band_lines rows (clip = the band).
std::vector<std::uint32_t> render(const soup& s, cull_mode cull, path p, int band_lines = 0, long* hooks = nullptr) {
    std::vector<std::uint32_t> image(static_cast<std::size_t>(W * H), 0);
    std::uint32_t current = 0;
    const auto vertex = [&](std::uint32_t i) { return s.verts[i]; };
    const auto hook = [&](std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, const clip_vertex<1>* v) {
        EXPECT_EQ(v[2].pos, s.verts[i2].pos);
        current = i0 * 65536u + i1 * 256u + i2;
        if (hooks != nullptr) ++*hooks;
        return true;
    };
    painter paint{W, &image, &current};
    draw_config cfg = make_config(W, H, cull);
    std::vector<frame_vertex<1>> fv(s.verts.size());
    if (p == path::per_corner) {
        EXPECT_EQ(draw_indexed<1>(s.m, cfg, vertex, hook, paint), status::ok);
    } else if (p == path::frame_vertices) {
        EXPECT_EQ(draw_indexed<1>(s.m, cfg, vertex, hook, paint, fv.data()), status::ok);
    } else {
        const int bands = (H + band_lines - 1) / band_lines;
        std::vector<std::uint16_t> bins(band_bin_entries(s.m.triangle_count, bands));
        band_frame<1> bf{fv.data(), bins.data(), band_lines, bands, bins.size()};
        for (int frame = 0; frame < 2; ++frame)  // the second frame re-runs the vertex pass by itself
            for (int y0 = 0; y0 < H; y0 += band_lines) {
                cfg.raster.clip = rect{0, y0, W, y0 + band_lines < H ? y0 + band_lines : H};
                EXPECT_EQ(draw_indexed<1>(s.m, cfg, vertex, hook, paint, &bf), status::ok);
            }
    }
    return image;
}

TEST(GeometryBandFrame, FrameVerticesDrawWhatTheCornerLoopDraws) {
    const std::uint32_t seed = geo_test::seed("GeometryBandFrame.FrameVertices");
    for (std::uint32_t round = 0; round < 20; ++round) {
        const soup s(seed + round, 60);
        for (const cull_mode cull : {cull_mode::none, cull_mode::back, cull_mode::front}) {
            long hooks_corner = 0, hooks_frame = 0;
            const auto a = render(s, cull, path::per_corner, 0, &hooks_corner);
            const auto b = render(s, cull, path::frame_vertices, 0, &hooks_frame);
            ASSERT_EQ(a, b) << "seed " << seed + round << " cull " << int(cull);
            EXPECT_LE(hooks_frame, hooks_corner);  // culled triangles skip the hook now
        }
    }
}

TEST(GeometryBandFrame, BandsAreBitIdenticalToTheFullFrameForEveryHeight) {
    const std::uint32_t seed = geo_test::seed("GeometryBandFrame.Bands");
    for (std::uint32_t round = 0; round < 8; ++round) {
        const soup s(seed + round, 80);
        for (const cull_mode cull : {cull_mode::none, cull_mode::back}) {
            const auto full = render(s, cull, path::per_corner);
            for (const int lines : {1, 2, 3, 5, 8, 16, 17, 47, 48, 100})
                ASSERT_EQ(render(s, cull, path::bands, lines), full)
                    << "seed " << seed + round << " band_lines " << lines << " cull " << int(cull);
        }
    }
}

// A vertex hook with the deferred form (frame_vertex.hpp): counts its varyings calls per vertex.
struct deferring_vertex {
    const soup* s;
    std::vector<int>* calls;
    [[nodiscard]] clip_vertex<1> operator()(std::uint32_t i) const { return s->verts[i]; }
    [[nodiscard]] vec4_16 position(std::uint32_t i) const { return s->verts[i].pos; }
    void varyings(std::uint32_t i, std::int32_t* v) const {
        ++(*calls)[i];
        v[0] = s->verts[i].v[0];
    }
};
static_assert(has_deferred_varyings<deferring_vertex>::value);

// Deferred varyings: the same image as the corner loop (full frame and bands), the varyings computed
// once per frame for exactly the vertices of triangles that reach the triangle hook (past reject and
// cull), and there before the hook sees them.
TEST(GeometryBandFrame, DeferredVaryingsOnlyForDrawnTriangles) {
    const std::uint32_t seed = geo_test::seed("GeometryBandFrame.Deferred");
    for (std::uint32_t round = 0; round < 12; ++round) {
        const soup s(seed + round, 70);
        for (const cull_mode cull : {cull_mode::none, cull_mode::back}) {
            for (const int lines : {0, 7, 48}) {
                std::vector<std::uint32_t> image(static_cast<std::size_t>(W * H), 0);
                std::uint32_t current = 0;
                std::vector<int> calls(s.verts.size(), 0), reached(s.verts.size(), 0);
                const auto hook = [&](std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, const clip_vertex<1>* v) {
                    const std::uint32_t i[3] = {i0, i1, i2};
                    for (int k = 0; k < 3; ++k) {
                        EXPECT_EQ(v[k].v[0], s.verts[i[k]].v[0]);
                        reached[i[k]] = 1;
                    }
                    current = i0 * 65536u + i1 * 256u + i2;
                    return true;
                };
                painter paint{W, &image, &current};
                draw_config cfg = make_config(W, H, cull);
                std::vector<frame_vertex<1>> fv(s.verts.size());
                deferring_vertex dv{&s, &calls};
                if (lines == 0) {
                    ASSERT_EQ(draw_indexed<1>(s.m, cfg, dv, hook, paint, fv.data()), status::ok);
                } else {
                    const int bands = (H + lines - 1) / lines;
                    std::vector<std::uint16_t> bins(band_bin_entries(s.m.triangle_count, bands));
                    band_frame<1> bf{fv.data(), bins.data(), lines, bands, bins.size()};
                    for (int y0 = 0; y0 < H; y0 += lines) {
                        cfg.raster.clip = rect{0, y0, W, y0 + lines < H ? y0 + lines : H};
                        ASSERT_EQ(draw_indexed<1>(s.m, cfg, dv, hook, paint, &bf), status::ok);
                    }
                }
                ASSERT_EQ(image, render(s, cull, path::per_corner)) << "seed " << seed + round << " lines " << lines;
                for (std::size_t i = 0; i < calls.size(); ++i) ASSERT_EQ(calls[i], reached[i]) << "vertex " << i;
            }
        }
    }
}

// Later bands of a frame skip the index validation only for the mesh the first band validated: a
// band drawn with another mesh (here one with a bad index) starts a new frame and is validated.
TEST(GeometryBandFrame, AnotherMeshOnALaterBandIsValidated) {
    const soup s(11, 30);
    soup bad(12, 30);
    bad.idx[4] = static_cast<std::uint16_t>(bad.verts.size());  // out of range
    std::vector<frame_vertex<1>> fv(std::max(s.verts.size(), bad.verts.size()));
    const int lines = 8, bands = (H + lines - 1) / lines;
    std::vector<std::uint16_t> bins(band_bin_entries(30, bands));
    band_frame<1> bf{fv.data(), bins.data(), lines, bands, bins.size()};
    span_sink sink(W, H);
    const auto vs = [&](std::uint32_t i) { return s.verts[i]; };
    const auto vb = [&](std::uint32_t i) { return bad.verts[i]; };
    draw_config cfg = make_config(W, H);
    cfg.raster.clip = rect{0, 0, W, lines};
    ASSERT_EQ(draw_indexed<1>(s.m, cfg, vs, accept_all{}, sink, &bf), status::ok);
    cfg.raster.clip = rect{0, lines, W, 2 * lines};
    EXPECT_EQ(draw_indexed<1>(bad.m, cfg, vb, accept_all{}, sink, &bf), status::bad_argument);
    cfg.raster.clip = rect{0, 2 * lines, W, 3 * lines};
    EXPECT_EQ(draw_indexed<1>(s.m, cfg, vs, accept_all{}, sink, &bf), status::ok);
    // The same mesh with an index changed in place after the frame's first band: every walked
    // triangle's indices are still checked, so the band fails instead of reaching past `fv`.
    soup t(13, 30);
    const auto vt = [&](std::uint32_t i) { return t.verts[i]; };
    std::vector<frame_vertex<1>> tv(t.verts.size());
    band_frame<1> tf{tv.data(), bins.data(), lines, bands, bins.size()};
    cfg.raster.clip = rect{0, 0, W, lines};
    ASSERT_EQ(draw_indexed<1>(t.m, cfg, vt, accept_all{}, sink, &tf), status::ok);
    for (auto& i : t.idx) i = static_cast<std::uint16_t>(t.verts.size() + 7);
    bool failed = false;
    for (int y0 = lines; y0 < H; y0 += lines) {
        cfg.raster.clip = rect{0, y0, W, y0 + lines < H ? y0 + lines : H};
        failed = failed || draw_indexed<1>(t.m, cfg, vt, accept_all{}, sink, &tf) == status::bad_argument;
    }
    EXPECT_TRUE(failed);
}

TEST(GeometryBandFrame, BadListsAreRejectedAndNoListsFallBack) {
    const soup s(7, 10);
    std::vector<frame_vertex<1>> fv(s.verts.size());
    std::vector<std::uint16_t> bins(band_bin_entries(s.m.triangle_count, 6));
    span_sink sink(W, H);
    const auto vertex = [&](std::uint32_t i) { return s.verts[i]; };
    band_frame<1> zero_lines{fv.data(), bins.data(), 0, 6};
    EXPECT_EQ(draw_indexed<1>(s.m, make_config(W, H), vertex, accept_all{}, sink, &zero_lines), status::bad_argument);
    // Too few bands for the frame's rows would drop the triangles binned past the last list; bins
    // shorter than the lists: a status, never a wrong picture.
    const int lines = 8, bands = (H + lines - 1) / lines;
    std::vector<std::uint16_t> enough(band_bin_entries(s.m.triangle_count, bands));
    band_frame<1> few_bands{fv.data(), enough.data(), lines, bands - 1, enough.size()};
    EXPECT_EQ(draw_indexed<1>(s.m, make_config(W, H), vertex, accept_all{}, sink, &few_bands), status::bad_argument);
    band_frame<1> short_bins{fv.data(), enough.data(), lines, bands, enough.size() - 1};
    EXPECT_EQ(draw_indexed<1>(s.m, make_config(W, H), vertex, accept_all{}, sink, &short_bins),
              status::buffer_too_small);
    band_frame<1> fits{fv.data(), enough.data(), lines, bands, enough.size()};
    EXPECT_EQ(draw_indexed<1>(s.m, make_config(W, H), vertex, accept_all{}, sink, &fits), status::ok);
    band_frame<1> no_bins{fv.data(), nullptr, 8, 6};
    EXPECT_EQ(draw_indexed<1>(s.m, make_config(W, H), vertex, accept_all{}, sink, &no_bins), status::ok);
    EXPECT_EQ(draw_indexed<1>(s.m, make_config(W, H), vertex, accept_all{}, sink, static_cast<band_frame<1>*>(nullptr)),
              status::ok);
}

TEST(GeometryBandFrame, ViewOutcodeEqualsThePlaneOutcode) {
    const std::uint32_t seed = geo_test::seed("GeometryBandFrame.ViewOutcode");
    std::mt19937_64 rng(seed);
    const viewport vp{3, -5, 240, 160};
    guard_band g{};
    ASSERT_EQ(make_guard_band(4, vp, g), status::ok);
    const clip_planes planes = view_volume_planes(vp, g);
    const auto any = [&]() {
        const int shift = static_cast<int>(rng() % 32);
        return q16_16::from_raw(static_cast<std::int32_t>(static_cast<std::int64_t>(rng() % (2ull << shift)) -
                                                          (std::int64_t(1) << shift)));
    };
    for (int i = 0; i < 200000; ++i) {
        const vec4_16 v{any(), any(), any(), any()};
        ASSERT_EQ(view_outcode(vp, g, v), outcode(planes, v)) << "seed " << seed;
    }
    const vec4_16 extreme{q16_16::from_raw(INT32_MIN), q16_16::from_raw(INT32_MAX), q16_16::from_raw(INT32_MIN),
                          q16_16::from_raw(INT32_MAX)};
    EXPECT_EQ(view_outcode(vp, g, extreme), outcode(planes, extreme));
}

TEST(GeometryBandFrame, SplitDotProductIsExact) {
    const std::uint32_t seed = geo_test::seed("GeometryBandFrame.SplitDot");
    std::mt19937_64 rng(seed);
    const std::int32_t edges[] = {INT32_MIN, INT32_MIN + 1, -65537, -65536, -65535, -1, 0, 1, 65535, 65536, INT32_MAX};
    const std::int16_t small[] = {INT16_MIN, -16384, -1, 0, 1, 16384, INT16_MAX};
    for (const std::int32_t a : edges)
        for (const std::int16_t b : small) {
            const std::int32_t row[3] = {a, a, a};
            const std::int16_t p[3] = {b, b, b};
            ASSERT_EQ(geo::dot_32x16_split(row, p), 3 * (std::int64_t(a) * b)) << a << " * " << b;
        }
    for (int i = 0; i < 1000000; ++i) {
        const std::int32_t row[3] = {static_cast<std::int32_t>(rng()), static_cast<std::int32_t>(rng()),
                                     static_cast<std::int32_t>(rng())};
        const std::int16_t p[3] = {static_cast<std::int16_t>(rng()), static_cast<std::int16_t>(rng()),
                                   static_cast<std::int16_t>(rng())};
        ASSERT_EQ(geo::dot_32x16_split(row, p), geo::dot_32x16(row, p)) << "seed " << seed;
    }
}

} // namespace

namespace {

TEST(GeometryBandFrame, SplitViewOutcodeEqualsThePlaneOutcode) {
    const std::uint32_t seed = geo_test::seed("GeometryBandFrame.SplitViewOutcode");
    std::mt19937_64 rng(seed);
    // The largest checked viewports of each sub_bits, off-centre ones and the bench's.
    const viewport vps[] = {{0, 0, 240, 240}, {3, -5, 240, 160}, {0, 0, 8192, 8192}, {-4096, 0, 8192, 1},
                            {0, 0, 2048, 2048}, {100, 200, 1, 1}};
    for (const viewport& vp : vps)
        for (int sub = 4; sub <= 8; ++sub) {
            guard_band g{};
            if (make_guard_band(sub, vp, g) != status::ok) continue;
            ASSERT_TRUE(geo::plane_pair_fits32(vp.width, g.kx) && geo::plane_pair_fits32(vp.height, g.ky));
            const clip_planes planes = view_volume_planes(vp, g);
            const auto any = [&]() {
                const int shift = static_cast<int>(rng() % 32);
                return q16_16::from_raw(static_cast<std::int32_t>(static_cast<std::int64_t>(rng() % (2ull << shift)) -
                                                                  (std::int64_t(1) << shift)));
            };
            for (int i = 0; i < 50000; ++i) {
                vec4_16 v{any(), any(), any(), any()};
                if (i % 4 == 0) v.x = q16_16::from_raw(static_cast<std::int32_t>(-std::int64_t(g.kx) * v.w.raw() / vp.width));
                ASSERT_EQ(view_outcode_split(vp, g, v), outcode(planes, v)) << "seed " << seed;
            }
            for (const std::int32_t a : {INT32_MIN, INT32_MIN + 1, -65536, -1, 0, 1, 65535, INT32_MAX})
                for (const std::int32_t b : {INT32_MIN, -65537, -1, 0, 1, 65536, INT32_MAX}) {
                    const vec4_16 v{q16_16::from_raw(a), q16_16::from_raw(b), q16_16::from_raw(a), q16_16::from_raw(b)};
                    const vec4_16 u{q16_16::from_raw(b), q16_16::from_raw(a), q16_16::from_raw(b), q16_16::from_raw(a)};
                    ASSERT_EQ(view_outcode_split(vp, g, v), outcode(planes, v)) << a << " " << b;
                    ASSERT_EQ(view_outcode_split(vp, g, u), outcode(planes, u)) << a << " " << b;
                }
        }
}

TEST(GeometryBandFrame, AreaSignIsTheSignOfTheWideArea) {
    const std::uint32_t seed = geo_test::seed("GeometryBandFrame.AreaSign");
    std::mt19937_64 rng(seed);
    const auto wide_sign = [](std::int32_t ax, std::int32_t ay, std::int32_t bx, std::int32_t by, std::int32_t cx,
                              std::int32_t cy) {
        const std::int64_t a = (std::int64_t(bx) - ax) * (std::int64_t(cy) - ay) - (std::int64_t(by) - ay) * (std::int64_t(cx) - ax);
        return a < 0 ? -1 : (a > 0 ? 1 : 0);
    };
    const std::int32_t lim = max_vertex_raw(4);
    // The edges of the 32-bit range: differences of -2^15, 2^15 - 1 and just outside.
    const std::int32_t d[] = {-32769, -32768, -32767, -1, 0, 1, 32766, 32767, 32768};
    for (const std::int32_t ux : d)
        for (const std::int32_t uy : d)
            for (const std::int32_t vx : d)
                for (const std::int32_t vy : d)
                    ASSERT_EQ(geo::area2_sign(5, -7, 5 + ux, -7 + uy, 5 + vx, -7 + vy),
                              wide_sign(5, -7, 5 + ux, -7 + uy, 5 + vx, -7 + vy));
    for (int i = 0; i < 1000000; ++i) {
        const std::int32_t span = std::int32_t(1) << (1 + rng() % 18);
        const auto r = [&] { return static_cast<std::int32_t>(rng() % (2u * static_cast<std::uint32_t>(span) + 1)) - span; };
        const std::int32_t ax = r(), ay = r();
        const auto near = [&](std::int32_t base) {
            const std::int64_t v = std::int64_t(base) + r();
            return static_cast<std::int32_t>(v < -lim ? -lim : (v > lim ? lim : v));
        };
        const std::int32_t bx = near(ax), by = near(ay), cx = (i % 8 == 0) ? bx : near(ax), cy = (i % 8 == 0) ? by : near(ay);
        ASSERT_EQ(geo::area2_sign(ax, ay, bx, by, cx, cy), wide_sign(ax, ay, bx, by, cx, cy)) << "seed " << seed;
    }
}

} // namespace
