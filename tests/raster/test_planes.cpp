// Attribute interpolation: span start values and the values a shader reaches at the far end of each
// span (start + k * step, modulo 2^32) against the exact plane in double, for random, steep and
// range-spanning triangles. Asserted bounds (plane.hpp), in raw 16.16 LSB with d = |x - rx| + |y - ry|
// the distance to the reference pixel (the one holding vertex a):
//   varyings: |got - exact| <= 0.5 * (1 + d) with raster_config::exact_varyings (and on the 64-bit
//             path), <= 1.126 + 0.626 * d with the fast varying planes (plane32.hpp make_plane_fast)
//   depth:    0 <= got - exact <= 1 + ex + ey + 1 (the bias keeps it at or above the exact value)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "q3d/raster/rasterize.hpp"
#include "q3d/shade/draw.hpp"
#include "raster_support.hpp"

using namespace raster_test;
using q3d::rect;

namespace {

constexpr int NV = 3;
using vtx = q3d::screen_vertex<NV>;

struct plane_d {
    double base, gx, gy, ax, ay;  // value = base + gx*(x - ax) + gy*(y - ay), x, y in subpixels
    double at(double x, double y) const { return base + gx * (x - ax) + gy * (y - ay); }
};

plane_d exact_plane(const vtx& a, const vtx& b, const vtx& c, double va, double vb, double vc) {
    const double e1x = b.x - a.x, e1y = b.y - a.y, e2x = c.x - a.x, e2y = c.y - a.y;
    const double det = e1x * e2y - e1y * e2x;
    return {va, ((vb - va) * e2y - (vc - va) * e1y) / det, ((vc - va) * e1x - (vb - va) * e2x) / det, double(a.x),
            double(a.y)};
}

struct worst {
    double var_err = 0, var_ratio = 0, z_below = 0, z_above = 0, z_ratio = 0;
    double fast_err = 0, fast_ratio = 0;  // the fast varying planes (make_plane_fast)
};

// The fast planes' bound at d steps from the reference pixel (plane32.hpp).
double fast_bound(double d) { return 1.126 + 0.626 * d; }

// Rasterizes abc into `clip` and checks the first and last pixel of every span, on the three set-up
// paths: 32-bit with fast varying planes (the default), 32-bit exact, 64-bit.
void check_triangle(const vtx& a, const vtx& b, const vtx& c, int n, rect clip, worst& w) {
    for (int path = 0; path < 3; ++path) {
    const bool wide = path == 2, fast = path == 0;
    q3d::raster_config cfg;
    cfg.sub_bits = n;
    cfg.clip = clip;
    cfg.cull = q3d::cull_mode::none;
    cfg.wide_setup = wide;
    cfg.exact_varyings = !fast;
    const double s = double(1 << n);
    const plane_d pz = exact_plane(a, b, c, a.z, b.z, c.z);
    plane_d pv[NV];
    for (int i = 0; i < NV; ++i) pv[i] = exact_plane(a, b, c, a.v[i], b.v[i], c.v[i]);
    const std::int64_t rx = a.x >> n, ry = a.y >> n;
    const std::int64_t minx = std::min({a.x, b.x, c.x}), maxx = std::max({a.x, b.x, c.x});
    const std::int64_t miny = std::min({a.y, b.y, c.y}), maxy = std::max({a.y, b.y, c.y});
    const double ex = double(((maxx - minx) >> n) + 1), ey = double(((maxy - miny) >> n) + 1);
    const q3d::status st = q3d::rasterize_triangle(a, b, c, cfg, [&](const q3d::span<NV>& sp) {
        for (int k : {0, sp.x1 - sp.x0 - 1}) {
            const int x = sp.x0 + k;
            const double cx = (x + 0.5) * s, cy = (sp.y + 0.5) * s;
            const double d = double(std::llabs(x - rx) + std::llabs(sp.y - ry));
            const std::uint32_t z = sp.z + static_cast<std::uint32_t>(k) * static_cast<std::uint32_t>(sp.dz);
            const double ze = pz.at(cx, cy) * 65536.0;
            const double dzv = double(z) - ze;
            w.z_below = std::min(w.z_below, dzv);
            w.z_above = std::max(w.z_above, dzv);
            w.z_ratio = std::max(w.z_ratio, dzv / (2 + ex + ey));
            ASSERT_GE(dzv, 0.0) << "depth below exact at " << x << "," << sp.y;
            ASSERT_LE(dzv, 2 + ex + ey) << "depth error at " << x << "," << sp.y;
            for (int i = 0; i < NV; ++i) {
                const std::uint32_t u = static_cast<std::uint32_t>(sp.v[i]) +
                                        static_cast<std::uint32_t>(k) * static_cast<std::uint32_t>(sp.dv[i]);
                const double got = double(static_cast<std::int32_t>(u));
                const double err = std::fabs(got - pv[i].at(cx, cy) * 65536.0);
                if (fast) {
                    w.fast_err = std::max(w.fast_err, err);
                    w.fast_ratio = std::max(w.fast_ratio, err / fast_bound(d));
                    ASSERT_LE(err, fast_bound(d)) << "fast varying " << i << " at " << x << "," << sp.y;
                    continue;
                }
                w.var_err = std::max(w.var_err, err);
                w.var_ratio = std::max(w.var_ratio, err / (0.5 * (1 + d)));
                ASSERT_LE(err, 0.5 * (1 + d)) << "varying " << i << " at " << x << "," << sp.y;
            }
        }
    });
    EXPECT_EQ(st, q3d::status::ok);
    }
}

vtx make(std::int64_t x, std::int64_t y, std::mt19937& rng, bool extremes) {
    std::uniform_int_distribution<int> z(0, 65535), v(-32767, 32767), pick(0, 2);
    vtx r{};
    r.x = static_cast<std::int32_t>(x);
    r.y = static_cast<std::int32_t>(y);
    r.z = static_cast<std::uint16_t>(extremes ? (pick(rng) == 0 ? 0 : 65535) : z(rng));
    for (int i = 0; i < NV; ++i) r.v[i] = extremes ? (pick(rng) == 0 ? -32767 : 32767) : v(rng);
    return r;
}

TEST(RasterPlanes, RandomTrianglesWithinBound) {
    std::mt19937 rng(seed("RasterPlanes.Random"));
    worst w;
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t s = std::int64_t(1) << n;
        for (int k = 0; k <= 9; ++k) {
            std::uniform_int_distribution<std::int64_t> p(-(s << k), (s << k) + 100 * s);
            for (int i = 0; i < 40; ++i)
                check_triangle(make(p(rng), p(rng), rng, i % 2), make(p(rng), p(rng), rng, i % 2),
                               make(p(rng), p(rng), rng, i % 2), n, rect{-5, -5, 140, 140}, w);
        }
    }
    std::printf("random: worst varying error %.1f LSB (%.2f of bound), fast planes %.1f LSB (%.2f of bound), depth "
                "error %.1f..%.1f LSB (%.2f of bound)\n",
                w.var_err, w.var_ratio, w.fast_err, w.fast_ratio, w.z_below, w.z_above, w.z_ratio);
}

TEST(RasterPlanes, SteepGradientsWrapButStayExact) {
    // Thin triangles with full-range attribute differences: steps beyond the int32 range wrap.
    std::mt19937 rng(seed("RasterPlanes.Steep"));
    worst w;
    bool wrapped = false;
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t s = std::int64_t(1) << n;
        std::uniform_int_distribution<std::int64_t> p(0, 60 * s), thin(1, s);
        for (int i = 0; i < 300; ++i) {
            const std::int64_t x = p(rng), y = p(rng), h = p(rng);
            const vtx a = make(x, y, rng, true), b = make(x + thin(rng), y + h, rng, true),
                      c = make(x - thin(rng), y + h, rng, true);
            const plane_d pz = exact_plane(a, b, c, a.z, b.z, c.z);
            wrapped = wrapped || std::fabs(pz.gx * double(s)) >= 32768.0;
            check_triangle(a, b, c, n, rect{0, 0, 130, 130}, w);
        }
    }
    EXPECT_TRUE(wrapped) << "the sweep should include steps beyond the int32 16.16 range";
    std::printf("steep: worst varying error %.1f LSB, fast planes %.1f LSB (%.2f of bound), depth error %.1f..%.1f LSB\n",
                w.var_err, w.fast_err, w.fast_ratio, w.z_below, w.z_above);
}

TEST(RasterPlanes, LongestSpansAcrossTheWholeRange) {
    // Vertex a at one corner of the range, spans reaching the other side: the far end of the longest
    // span the rasterizer accepts. Also the documented overall bounds: varyings < 0.25 units, depth
    // error < 0.5 units.
    std::mt19937 rng(seed("RasterPlanes.Longest"));
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t lim = q3d::max_vertex_raw(n);
        const int r = q3d::max_coord_range(n) + 1;
        worst w;
        for (int i = 0; i < 3; ++i) {
            const vtx a = make(-lim, -lim, rng, i == 0), b = make(lim, -lim + 7, rng, i == 0),
                      c = make(-lim + 3, lim, rng, i == 0);
            check_triangle(a, b, c, n, rect{-r, -r, r, r}, w);
        }
        EXPECT_LT(w.var_err, 65536.0 / 4) << n;
        EXPECT_LT(w.fast_err, 65536.0 / 3) << n;  // 1.126 + 0.626 * 2 (2R + 2) < 2^14.33
        EXPECT_LT(w.z_above, 65536.0 / 2) << n;
        std::printf("sub_bits %d whole range: worst varying error %.0f LSB (2^-16), fast planes %.0f, depth %.0f LSB\n",
                    n, w.var_err, w.fast_err, w.z_above);
    }
}

TEST(RasterPlanes, DepthAtTheNearPlaneNeverWraps) {
    // z = 0 at every vertex: the stored integer depth must be 0, never 65535.
    for (int n = 4; n <= 8; ++n) {
        q3d::raster_config cfg;
        cfg.sub_bits = n;
        cfg.clip = rect{0, 0, 64, 64};
        cfg.cull = q3d::cull_mode::none;
        const std::int64_t s = std::int64_t(1) << n;
        vtx a{}, b{}, c{};
        a.x = 3;
        a.y = 5;
        b.x = static_cast<std::int32_t>(60 * s + 3);
        b.y = static_cast<std::int32_t>(s);
        c.x = static_cast<std::int32_t>(7 * s);
        c.y = static_cast<std::int32_t>(63 * s + 1);
        std::uint32_t worst_z = 0;
        const q3d::status st = q3d::rasterize_triangle(a, b, c, cfg, [&](const q3d::span<NV>& sp) {
            std::uint32_t z = sp.z;
            for (int x = sp.x0; x < sp.x1; ++x, z += static_cast<std::uint32_t>(sp.dz)) worst_z = std::max(worst_z, z);
        });
        EXPECT_EQ(st, q3d::status::ok);
        EXPECT_LT(worst_z >> 16, 1u) << n;
    }
}

// Every span field, for comparing the two set-up paths bit for bit.
std::vector<std::int64_t> spans_of(const vtx& a, const vtx& b, const vtx& c, int n, rect clip, bool wide) {
    q3d::raster_config cfg;
    cfg.sub_bits = n;
    cfg.clip = clip;
    cfg.cull = q3d::cull_mode::none;
    cfg.wide_setup = wide;
    cfg.exact_varyings = true;  // the fast varying planes exist on the 32-bit path only
    std::vector<std::int64_t> out;
    const q3d::status st = q3d::rasterize_triangle(a, b, c, cfg, [&](const q3d::span<NV>& sp) {
        out.insert(out.end(), {sp.y, sp.x0, sp.x1, sp.z, sp.dz});
        for (int i = 0; i < NV; ++i) out.insert(out.end(), {sp.v[i], sp.dv[i]});
    });
    EXPECT_EQ(st, q3d::status::ok);
    return out;
}

// The 32-bit set-up (plane32.hpp, edge_dda<int32_t>) against the 64-bit one: identical spans for
// random triangles of every size around the setup_fits32 limit, thin ones with wrapping steps and
// full-range attributes; both paths must actually be taken.
TEST(RasterPlanes, BothSetupPathsGiveIdenticalSpans) {
    std::mt19937 rng(seed("RasterPlanes.BothPaths"));
    long narrow = 0, wide = 0, spans = 0;
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t s = std::int64_t(1) << n;
        for (int k = 0; k <= 14; ++k) {
            std::uniform_int_distribution<std::int64_t> off(-(std::int64_t(1) << k), std::int64_t(1) << k),
                centre(-10 * s, 40 * s), thin(0, 3);
            for (int i = 0; i < 60; ++i) {
                const std::int64_t cx = centre(rng), cy = centre(rng);
                const bool sliver = i % 3 == 0;
                const std::int64_t bx = cx + off(rng), by = cy + off(rng);
                const vtx a = make(cx, cy, rng, i % 2), b = make(bx, by, rng, i % 2),
                          c = sliver ? make(bx + thin(rng), by - thin(rng) + 1, rng, true) : make(cx + off(rng), cy + off(rng), rng, i % 2);
                const std::int64_t ex = std::max({a.x, b.x, c.x}) - std::min({a.x, b.x, c.x});
                const std::int64_t ey = std::max({a.y, b.y, c.y}) - std::min({a.y, b.y, c.y});
                const auto got = spans_of(a, b, c, n, rect{-8, -8, 40, 40}, false);
                ASSERT_EQ(got, spans_of(a, b, c, n, rect{-8, -8, 40, 40}, true))
                    << "n " << n << " (" << a.x << "," << a.y << ") (" << b.x << "," << b.y << ") (" << c.x << ","
                    << c.y << ")";
                (q3d::detail::setup_fits32(static_cast<std::int32_t>(ex), static_cast<std::int32_t>(ey), n) ? narrow : wide) +=
                    !got.empty();
                spans += static_cast<long>(got.size());
            }
        }
    }
    std::printf("both paths: %ld drawn triangles set up in 32 bits, %ld in 64 bits, %ld span words equal\n", narrow,
                wide, spans);
    EXPECT_GT(narrow, 500);
    EXPECT_GT(wide, 100);
}

// plane32.hpp's reciprocal set-up against plane.hpp's divisions, directly (on 64-bit hosts the
// rasterizer itself uses the divisions): random triangles up to the setup_fits32 limit, slivers with
// wrapping steps, extreme attribute values and biases; every field must be equal.
TEST(RasterPlanes, ReciprocalPlanesEqualDividedPlanes) {
    std::mt19937 rng(seed("RasterPlanes.Reciprocal"));
    long checked = 0;
    for (int n = 4; n <= 8; ++n) {
        const std::int32_t lim = std::int32_t(1) << (30 - n);
        for (int k = 1; k <= 14; ++k) {
            std::uniform_int_distribution<std::int32_t> off(0, std::int32_t(1) << k), pos(-70000, 70000);
            for (int i = 0; i < 400; ++i) {
                const std::int32_t x0 = pos(rng), y0 = pos(rng);
                const vtx a = make(x0 + off(rng), y0 + off(rng), rng, i % 3 == 0),
                          b = make(x0 + off(rng), y0 + off(rng), rng, i % 3 == 1),
                          c = make(x0 + off(rng), y0 + (i % 5 == 0 ? off(rng) % 3 : off(rng)), rng, i % 3 == 2);
                const std::int32_t ex = std::max({a.x, b.x, c.x}) - std::min({a.x, b.x, c.x});
                const std::int32_t ey = std::max({a.y, b.y, c.y}) - std::min({a.y, b.y, c.y});
                if (!q3d::detail::setup_fits32(ex, ey, n) || ex * ey > lim) continue;
                const std::int64_t area2 = q3d::triangle_area2(a, b, c);
                if (area2 == 0) continue;
                const auto f32 = q3d::detail::make_plane_frame32(a.x, a.y, b.x, b.y, c.x, c.y,
                                                                 static_cast<std::int32_t>(area2), n);
                const auto f64 = q3d::detail::make_plane_frame(a.x, a.y, b.x, b.y, c.x, c.y, n);
                for (int j = 0; j <= NV; ++j) {
                    const std::int32_t va = j == NV ? a.z : a.v[j], vb = j == NV ? b.z : b.v[j], vc = j == NV ? c.z : c.v[j];
                    const std::int32_t bias = j == NV ? q3d::detail::depth_bias(ex, ey, n) : 0;
                    const q3d::detail::plane p = q3d::detail::make_plane32(f32, va, vb, vc, bias);
                    const q3d::detail::plane q = q3d::detail::make_plane(f64, va, vb, vc, bias);
                    ASSERT_TRUE(p.base == q.base && p.step_x == q.step_x && p.step_y == q.step_y && p.rx == q.rx &&
                                p.ry == q.ry)
                        << "n " << n << " (" << a.x << "," << a.y << ") (" << b.x << "," << b.y << ") (" << c.x << ","
                        << c.y << ") values " << va << " " << vb << " " << vc;
                    ++checked;
                }
            }
        }
    }
    std::printf("reciprocal planes: %ld planes equal to the divided ones\n", checked);
    EXPECT_GT(checked, 50000);
}

// make_plane_fast directly against the exact plane (long double): each step within 0.626 LSB of
// 2^-16, the base within 1.126, whenever its guard lets it answer; the guard refuses only steep planes
// (a step of 2^(15-N) units a pixel or more), and then make_triangle_planes sets the plane up exactly.
TEST(RasterPlanes, FastPlanesWithinTheirBound) {
    std::mt19937 rng(seed("RasterPlanes.Fast"));
    long taken = 0, refused = 0, refused_gentle = 0;
    double worst_step = 0, worst_base = 0;
    for (int n = 4; n <= 8; ++n) {
        for (int k = 1; k <= 13; ++k) {
            std::uniform_int_distribution<std::int32_t> off(0, std::int32_t(1) << k), pos(-70000, 70000);
            for (int i = 0; i < 300; ++i) {
                const std::int32_t x0 = pos(rng), y0 = pos(rng);
                const vtx a = make(x0 + off(rng), y0 + off(rng), rng, i % 4 == 0);
                vtx b = make(x0 + off(rng), y0 + off(rng), rng, false),
                    c = make(x0 + off(rng), y0 + (i % 5 == 0 ? off(rng) % 3 : off(rng)), rng, false);
                for (int j = 0; j < NV; ++j) {  // differences from full range down to a few units
                    b.v[j] = a.v[j] + (b.v[j] - a.v[j]) / (1 << (i % 14));
                    c.v[j] = a.v[j] + (c.v[j] - a.v[j]) / (1 << (i % 14));
                }
                const std::int32_t ex = std::max({a.x, b.x, c.x}) - std::min({a.x, b.x, c.x});
                const std::int32_t ey = std::max({a.y, b.y, c.y}) - std::min({a.y, b.y, c.y});
                if (!q3d::detail::setup_fits32(ex, ey, n)) continue;
                const std::int64_t area2 = q3d::triangle_area2(a, b, c);
                if (area2 == 0) continue;
                const auto f = q3d::detail::make_plane_frame32(a.x, a.y, b.x, b.y, c.x, c.y,
                                                               static_cast<std::int32_t>(area2), n);
                for (int j = 0; j < NV; ++j) {
                    const long double d1 = b.v[j] - a.v[j], d2 = c.v[j] - a.v[j];
                    const long double A = static_cast<long double>(area2), S = std::ldexp(1.0L, n);
                    const long double gx = (d1 * f.e2y - d2 * f.e1y) / A, gy = (d2 * f.e1x - d1 * f.e2x) / A;
                    const long double tx = gx * S * 65536, ty = gy * S * 65536;  // per pixel, 16 fraction bits
                    q3d::detail::plane p{};
                    if (!q3d::detail::make_plane_fast(f, a.v[j], b.v[j], c.v[j], p)) {
                        ++refused;
                        const long double limit = std::ldexp(1.0L, 31 - n) - 2;  // the guard, with its rounding
                        refused_gentle += std::fabs(tx) < limit && std::fabs(ty) < limit;
                        continue;
                    }
                    ++taken;
                    const long double sx = static_cast<std::int32_t>(p.step_x), sy = static_cast<std::int32_t>(p.step_y);
                    worst_step = std::max({worst_step, double(std::fabs(sx - tx)), double(std::fabs(sy - ty))});
                    const long double base = a.v[j] * 65536.0L + (gx * f.ox + gy * f.oy) * 65536;
                    const long double got = static_cast<std::int32_t>(p.base);
                    // base modulo 2^32, compared as the nearest representative
                    long double diff = std::fmod(got - base, 4294967296.0L);
                    if (diff > 2147483648.0L) diff -= 4294967296.0L;
                    if (diff < -2147483648.0L) diff += 4294967296.0L;
                    worst_base = std::max(worst_base, double(std::fabs(diff)));
                    ASSERT_LE(std::fabs(sx - tx), 0.626L) << "n " << n << " values " << a.v[j] << " " << b.v[j] << " " << c.v[j];
                    ASSERT_LE(std::fabs(sy - ty), 0.626L);
                    ASSERT_LE(std::fabs(diff), 1.126L);
                }
            }
        }
    }
    std::printf("fast planes: %ld taken, %ld refused (%ld of them below the guard's limit); worst step error %.3f, "
                "base %.3f LSB of 2^-16\n", taken, refused, refused_gentle, worst_step, worst_base);
    EXPECT_GT(taken, 20000);
    EXPECT_GT(refused, 0);             // steep planes are in the sweep
    EXPECT_EQ(refused_gentle, 0);      // and only those are refused
}

// What gouraud_shader relies on to skip its clamp: at every covered pixel, on every set-up path, a
// varying lies between its vertex values up to 0.31 units, so 8.7 intensities in [0, 32640] plus half
// an LSB (64 units) shift to 0..255. Random, thin and whole-range triangles, extreme intensities.
TEST(RasterPlanes, VertexRangeHoldsAtEveryPixel) {
    std::mt19937 rng(seed("RasterPlanes.VertexRange"));
    std::uniform_int_distribution<int> pick(0, 3), mid(0, 32640);
    long pixels = 0;
    double worst = 0;
    for (int n = 4; n <= 8; ++n) {
        const std::int64_t lim = q3d::max_vertex_raw(n), s = std::int64_t(1) << n;
        for (int i = 0; i < 240; ++i) {
            const std::int64_t range = i % 8 == 0 ? lim : (s << (i % 12));
            std::uniform_int_distribution<std::int64_t> p(-range, range), thin(0, 2 * s);
            vtx v[3]{};
            for (int j = 0; j < 3; ++j) {
                v[j].x = static_cast<std::int32_t>(p(rng));
                // thin: the third vertex just below the second (towards the origin: never past lim)
                v[j].y = static_cast<std::int32_t>(j == 2 && i % 3 == 0 ? (v[1].y > 0 ? v[1].y - thin(rng) : v[1].y + thin(rng))
                                                                      : p(rng));
                for (int c = 0; c < NV; ++c) {
                    const int k = pick(rng);
                    v[j].v[c] = k == 0 ? 0 : (k == 1 ? 32640 : mid(rng));
                }
            }
            for (int path = 0; path < 3; ++path) {
                q3d::raster_config cfg;
                cfg.sub_bits = n;
                cfg.clip = rect{-40, -40, 60, 60};
                cfg.cull = q3d::cull_mode::none;
                cfg.wide_setup = path == 2;
                cfg.exact_varyings = path == 1;
                const q3d::status st = q3d::rasterize_triangle(v[0], v[1], v[2], cfg, [&](const q3d::span<NV>& sp) {
                    for (int c = 0; c < NV; ++c) {
                        const int lo = std::min({v[0].v[c], v[1].v[c], v[2].v[c]}), hi = std::max({v[0].v[c], v[1].v[c], v[2].v[c]});
                        std::uint32_t u = static_cast<std::uint32_t>(sp.v[c]);
                        for (int x = sp.x0; x < sp.x1; ++x, u += static_cast<std::uint32_t>(sp.dv[c])) {
                            const double got = static_cast<std::int32_t>(u) / 65536.0;
                            const double out = std::max(lo - got, got - hi);
                            worst = std::max(worst, out);
                            ASSERT_LE(out, 0.31) << "n " << n << " path " << path << " at " << x << "," << sp.y;
                            ASSERT_LE((u + (1u << 22)) >> 23, 255u);
                            ++pixels;
                        }
                    }
                });
                ASSERT_EQ(st, q3d::status::ok);
            }
        }
    }
    std::printf("vertex range: %ld pixel values, worst %.5f units outside the vertex values\n", pixels, worst);
    EXPECT_GT(pixels, 100000);
}

TEST(RasterPlanes, SetupFits32Limits) {
    for (int n = 4; n <= 8; ++n) {
        const std::int32_t lim = std::int32_t(1) << (30 - n);
        EXPECT_TRUE(q3d::detail::setup_fits32(16383, lim / 16383, n));
        EXPECT_FALSE(q3d::detail::setup_fits32(16384, 1, n));
        EXPECT_FALSE(q3d::detail::setup_fits32(1, 16384, n));
        EXPECT_FALSE(q3d::detail::setup_fits32(lim / 8192 + 1, 8192, n));
        EXPECT_TRUE(q3d::detail::setup_fits32(lim / 8192, 8192, n));
    }
    // 240x240 at sub_bits 4: every triangle inside the viewport fits.
    EXPECT_TRUE(q3d::detail::setup_fits32(240 * 16, 240 * 16, 4));
}

struct no_depth_sink {
    static constexpr bool uses_depth = false;
    long nonzero = 0, spans = 0;
    void operator()(const q3d::span<NV>& sp) {
        ++spans;
        nonzero += sp.z != 0 || sp.dz != 0;
    }
};

// Every shading kernel declares uses_depth from its depth type: no depth plane without a depth buffer.
template <template <class, class> class K>
constexpr bool honest = !q3d::span_uses_depth_v<K<q3d::framebuffer<q3d::rgb565>, q3d::no_depth>> &&
                        q3d::span_uses_depth_v<K<q3d::framebuffer<q3d::rgb565>, q3d::depth_buffer>>;
template <class T, class D>
using phong_k = q3d::shade::phong_shader<T, D, 0>;
template <class T, class D>
using combined_k = q3d::shade::combined_shader<T, D, 0>;
template <class T, class D>
using adaptive_k = q3d::shade::adaptive_shader<T, D, 0>;
template <class T, class D>
using gouraud_k = q3d::shade::gouraud_shader<T, D>;
template <class T, class D>
using flat_k = q3d::shade::flat_shader<T, D>;
static_assert(honest<gouraud_k> && honest<flat_k> && honest<phong_k> && honest<combined_k> && honest<adaptive_k>);

TEST(RasterPlanes, ShadersWithoutDepthGetNoDepthPlane) {
    static_assert(!q3d::span_uses_depth_v<no_depth_sink&>);
    static_assert(q3d::span_uses_depth_v<void (*)(const q3d::span<NV>&)>);
    q3d::raster_config cfg;
    cfg.clip = rect{0, 0, 64, 64};
    cfg.cull = q3d::cull_mode::none;
    vtx a{}, b{}, c{};
    a.z = 100;
    b.x = 900;
    b.z = 60000;
    c.y = 900;
    c.z = 3000;
    no_depth_sink sink;
    EXPECT_EQ(q3d::rasterize_triangle(a, b, c, cfg, sink), q3d::status::ok);
    EXPECT_GT(sink.spans, 0);
    EXPECT_EQ(sink.nonzero, 0);
    long with_depth = 0;
    EXPECT_EQ(q3d::rasterize_triangle(a, b, c, cfg, [&](const q3d::span<NV>& sp) { with_depth += sp.dz != 0; }),
              q3d::status::ok);
    EXPECT_GT(with_depth, 0);
}

// A random triangle of M varyings around a 64 x 64 clip (subpixel 4), and the config that draws
// it (no culling): the set-up of the varyings_used and window tests.
template <int M>
void random_triangle(std::mt19937& rng, q3d::screen_vertex<M> (&v)[3]) {
    std::uniform_int_distribution<int> pos(-200, 64 * 16 + 200), val(-32767, 32767);
    for (auto& p : v) {
        p.x = pos(rng);
        p.y = pos(rng);
        p.z = static_cast<std::uint16_t>(std::uniform_int_distribution<int>(0, 65535)(rng));
        for (int i = 0; i < M; ++i) p.v[i] = val(rng);
    }
}
q3d::raster_config clip64_config() {
    q3d::raster_config cfg;
    cfg.clip = rect{0, 0, 64, 64};
    cfg.cull = q3d::cull_mode::none;
    return cfg;
}

// A shader with varyings_used (rasterize.hpp) gets planes only for the varyings it reads: those are
// the spans every shader gets, the others are 0. Random triangles, every mask of the three varyings.
struct masked_sink {
    std::uint32_t mask = 0;
    std::vector<q3d::span<NV>> spans;
    void begin_triangle(const vtx&, const vtx&, const vtx&) {}
    std::uint32_t varyings_used() const { return mask; }
    void operator()(const q3d::span<NV>& sp) { spans.push_back(sp); }
};

TEST(RasterPlanes, VaryingsUsedSetsUpOnlyThoseVaryings) {
    static_assert(q3d::has_varyings_used<masked_sink>::value && !q3d::has_varyings_used<no_depth_sink>::value);
    std::mt19937 rng(raster_test::seed("VaryingsUsedSetsUpOnlyThoseVaryings"));
    const q3d::raster_config cfg = clip64_config();
    long checked = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        vtx v[3]{};
        random_triangle(rng, v);
        std::vector<q3d::span<NV>> all;
        ASSERT_EQ(q3d::rasterize_triangle(v[0], v[1], v[2], cfg, [&](const q3d::span<NV>& sp) { all.push_back(sp); }),
                  q3d::status::ok);
        masked_sink m;
        m.mask = static_cast<std::uint32_t>(trial % 8);
        ASSERT_EQ(q3d::rasterize_triangle(v[0], v[1], v[2], cfg, m), q3d::status::ok);
        ASSERT_EQ(m.spans.size(), all.size());
        for (std::size_t k = 0; k < all.size(); ++k) {
            const q3d::span<NV>&a = all[k], &b = m.spans[k];
            ASSERT_TRUE(a.y == b.y && a.x0 == b.x0 && a.x1 == b.x1 && a.z == b.z && a.dz == b.dz);
            for (int i = 0; i < NV; ++i) {
                const bool used = ((m.mask >> i) & 1u) != 0;
                EXPECT_EQ(b.v[i], used ? a.v[i] : 0) << "trial " << trial << " varying " << i;
                EXPECT_EQ(b.dv[i], used ? a.dv[i] : 0) << "trial " << trial << " varying " << i;
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000);
}

} // namespace

// A shader with a window (rasterize.hpp, span_window) gets spans of W varyings: those of its window
// [first, first + W) of the vertices' 6, as a shader of all 6 gets them (the same planes), with
// varyings_used's bits counted from first. Random triangles, every first the clamp allows and two
// outside it (clamped), every mask of the window.
namespace {
struct window_sink {
    static constexpr int span_varyings = 3;
    int first = 0;
    bool begun = false;  // first_varying answers 0 before begin_triangle: asked too early, the spans differ
    std::uint32_t mask = 7;
    std::vector<q3d::span<3>> spans;
    void begin_triangle(const q3d::screen_vertex<6>&, const q3d::screen_vertex<6>&, const q3d::screen_vertex<6>&) {
        begun = true;
    }
    std::uint32_t varyings_used() const { return mask; }
    int first_varying() const { return begun ? first : 0; }
    void operator()(const q3d::span<3>& sp) { spans.push_back(sp); }
};
} // namespace

TEST(RasterPlanes, AWindowGetsThoseVaryingsOnly) {
    static_assert(q3d::span_window<window_sink, 6>::value == 3 && q3d::span_window<window_sink, 2>::value == 2 &&
                  q3d::span_window<masked_sink, 6>::value == 6);
    std::mt19937 rng(raster_test::seed("AWindowGetsThoseVaryingsOnly"));
    q3d::raster_config cfg = clip64_config();
    long checked = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        q3d::screen_vertex<6> v[3]{};
        random_triangle(rng, v);
        cfg.exact_varyings = (trial / 48) % 2 == 0;  // the fast and the exact plane set-up,
        cfg.wide_setup = (trial / 96) % 2 == 1;      // the 32-bit and the 64-bit one, with every first
        std::vector<q3d::span<6>> all;
        ASSERT_EQ(q3d::rasterize_triangle(v[0], v[1], v[2], cfg, [&](const q3d::span<6>& sp) { all.push_back(sp); }),
                  q3d::status::ok);
        window_sink w;
        w.first = trial % 6 - 1;  // -1 and 4 are clamped to 0 and 3
        w.mask = static_cast<std::uint32_t>((trial / 6) % 8);
        const int first = w.first < 0 ? 0 : (w.first > 3 ? 3 : w.first);
        ASSERT_EQ(q3d::rasterize_triangle(v[0], v[1], v[2], cfg, w), q3d::status::ok);
        ASSERT_EQ(w.spans.size(), all.size());
        for (std::size_t k = 0; k < all.size(); ++k) {
            const q3d::span<6>& a = all[k];
            const q3d::span<3>& b = w.spans[k];
            ASSERT_TRUE(a.y == b.y && a.x0 == b.x0 && a.x1 == b.x1 && a.z == b.z && a.dz == b.dz);
            for (int i = 0; i < 3; ++i) {
                const bool used = ((w.mask >> i) & 1u) != 0;
                EXPECT_EQ(b.v[i], used ? a.v[first + i] : 0) << "trial " << trial << " varying " << i;
                EXPECT_EQ(b.dv[i], used ? a.dv[first + i] : 0) << "trial " << trial << " varying " << i;
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000);
}

// A shader whose begin_triangle takes the area (rasterize.hpp, has_begin_triangle_area) gets
// triangle_area2's value, once per triangle that produces spans, before them.
namespace {
struct area_sink {
    std::int64_t area2 = 0;
    int begins = 0, spans_before = 0, spans = 0;
    void begin_triangle(const vtx&, const vtx&, const vtx&) { ADD_FAILURE() << "the area form is preferred"; }
    void begin_triangle(const vtx&, const vtx&, const vtx&, std::int64_t a) {
        area2 = a;
        ++begins;
        spans_before = spans;
    }
    void operator()(const q3d::span<NV>&) { ++spans; }
};
} // namespace

TEST(RasterPlanes, BeginTriangleGetsTheArea) {
    static_assert(q3d::has_begin_triangle_area<area_sink, vtx>::value &&
                  !q3d::has_begin_triangle_area<masked_sink, vtx>::value);
    std::mt19937 rng(raster_test::seed("BeginTriangleGetsTheArea"));
    q3d::raster_config cfg = clip64_config();
    int drawn = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        vtx v[3]{};
        random_triangle(rng, v);
        cfg.wide_setup = trial % 2 == 1;  // the area in 32 and in 64 bits
        area_sink a;
        ASSERT_EQ(q3d::rasterize_triangle(v[0], v[1], v[2], cfg, a), q3d::status::ok);
        if (a.spans == 0) continue;
        ++drawn;
        ASSERT_EQ(a.begins, 1);
        EXPECT_EQ(a.spans_before, 0);
        EXPECT_EQ(a.area2, q3d::triangle_area2(v[0], v[1], v[2])) << "trial " << trial;
    }
    EXPECT_GT(drawn, 500);
}
