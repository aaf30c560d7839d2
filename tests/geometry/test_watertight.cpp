// Watertightness of clipped meshes: tessellated planes through and behind the camera at random
// orientations, every pixel compared with an analytic ray-plane reference. GEO_DEBUG=1 in the
// environment prints each overlapped pixel and the triangles that wrote it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "geo_seed.hpp"
#include "geo_support.hpp"
#include "q3d/geometry/pipeline.hpp"
#include "test_scene.hpp"

using namespace q3d;
using namespace geo_test;

namespace {

// A plane through o spanned by orthonormal u, v (view space), as a grid of (n x n) quads over
// [-extent, extent]^2.
struct grid_plane {
    double o[3], u[3], v[3], extent;
};

// Reference: does the ray through pixel centre (sx, sy) hit the grid between near and far?
bool grid_covers(const grid_plane& g, double sx, double sy) {
    const double d[3] = {((sx / W) * 2.0 - 1.0) / (focal * H / W), (1.0 - (sy / H) * 2.0) / focal, -1.0};
    // o + a u + b v = t d  ->  [u v -d] (a b t)^T = -o, Cramer's rule.
    const double m[3][3] = {{g.u[0], g.v[0], -d[0]}, {g.u[1], g.v[1], -d[1]}, {g.u[2], g.v[2], -d[2]}};
    const double r[3] = {-g.o[0], -g.o[1], -g.o[2]};
    auto det3 = [](const double a[3][3]) {
        return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    const double det = det3(m);
    if (std::fabs(det) < 1e-12) return false;
    double sol[3];
    for (int c = 0; c < 3; ++c) {
        double mc[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) mc[i][j] = j == c ? r[i] : m[i][j];
        sol[c] = det3(mc) / det;
    }
    const double t = sol[2];  // = w = distance along -z
    return t >= near_d && t <= far_d && std::fabs(sol[0]) <= g.extent && std::fabs(sol[1]) <= g.extent;
}

} // namespace

namespace {

struct grid_result {
    long gaps = 0, overlaps = 0, covered = 0;
};

// Tessellated planes through and behind the camera at random orientations, extent units from their
// centre, back faces culled: counts pixels the reference covers (away from its boundary) that stay
// empty (gaps, cracks) and pixels written twice (overlaps).
grid_result draw_random_grids(std::uint32_t seed, double extent, int grids) {
    grid_result res;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ang(-3.14159, 3.14159), off(-3.0, 3.0);
    const int n = 12;
    for (int iter = 0; iter < grids; ++iter) {
        const double yaw = ang(rng), pitch = ang(rng) * 0.5;
        grid_plane g{};
        g.u[0] = std::cos(yaw);
        g.u[2] = std::sin(yaw);
        // v = rotate (0, 1, 0) by pitch about u.
        const double cu[3] = {0, 1, 0};
        const double uxc[3] = {g.u[1] * cu[2] - g.u[2] * cu[1], g.u[2] * cu[0] - g.u[0] * cu[2], g.u[0] * cu[1] - g.u[1] * cu[0]};
        for (int k = 0; k < 3; ++k) g.v[k] = cu[k] * std::cos(pitch) + uxc[k] * std::sin(pitch);
        g.extent = extent;
        // Seen edge-on, a rounded plane folds on screen (thin triangles flip), as on any rasterizer; so
        // keep the eye at least 0.5 off the plane, on its front side, and cull back faces.
        const double nrm[3] = {g.u[1] * g.v[2] - g.u[2] * g.v[1], g.u[2] * g.v[0] - g.u[0] * g.v[2],
                               g.u[0] * g.v[1] - g.u[1] * g.v[0]};
        double on = 0;
        do {
            g.o[0] = off(rng);
            g.o[1] = off(rng);
            g.o[2] = off(rng) - 2.0;
            on = g.o[0] * nrm[0] + g.o[1] * nrm[1] + g.o[2] * nrm[2];
        } while (std::fabs(on) < 0.5);
        if (on > 0)
            for (double& c : g.v) c = -c;  // eye on the +u x v side: counter-clockwise as seen
        std::vector<clip_vertex<1>> verts;
        std::vector<std::uint16_t> idx;
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const double a = -g.extent + 2 * g.extent * i / n, b = -g.extent + 2 * g.extent * j / n;
                verts.push_back(view_point(g.o[0] + a * g.u[0] + b * g.v[0], g.o[1] + a * g.u[1] + b * g.v[1],
                                           g.o[2] + a * g.u[2] + b * g.v[2]));
            }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const auto v = static_cast<std::uint16_t>(j * (n + 1) + i);
                const auto r = static_cast<std::uint16_t>(v + 1), u = static_cast<std::uint16_t>(v + n + 1),
                           ur = static_cast<std::uint16_t>(v + n + 2);
                idx.insert(idx.end(), {v, r, ur, v, ur, u});
            }
        span_sink sink(W, H);
        EXPECT_EQ(draw_clip_triangles<1>(verts, idx, make_config(W, H, cull_mode::back), sink), status::ok);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const int c = sink.at(x, y);
                res.covered += c > 0;
                if (c > 1) {
                    ++res.overlaps;  // wherever it is
                    if (std::getenv("GEO_DEBUG")) std::printf("grid %d: pixel %d,%d written %d times\n", iter, x, y, c);
                    if (std::getenv("GEO_DEBUG"))
                        for (size_t t = 0; t < idx.size() / 3; ++t) {
                            span_sink one(W, H);
                            const std::vector<clip_vertex<1>> tv = {verts[idx[3 * t]], verts[idx[3 * t + 1]], verts[idx[3 * t + 2]]};
                            (void)draw_clip_triangles<1>(tv, {0, 1, 2}, make_config(W, H, cull_mode::back), one);
                            if (one.at(x, y) == 0) continue;
                            std::printf(" tri %zu (%d %d %d):", t, idx[3 * t], idx[3 * t + 1], idx[3 * t + 2]);
                            for (auto& q : tv)
                                std::printf(" {%.9g,%.9g,%.9g,%.9g}", to_d(q.pos.x), to_d(q.pos.y), to_d(q.pos.z), to_d(q.pos.w));
                            std::printf("\n");
                        }
                }
                const bool ref = grid_covers(g, x + 0.5, y + 0.5);
                bool edge = false;
                for (int k = 0; k < 8 && !edge; ++k)
                    edge = grid_covers(g, x + 0.5 + 0.15 * std::cos(k * 0.785398), y + 0.5 + 0.15 * std::sin(k * 0.785398)) != ref;
                if (!edge && (c > 0) != ref) {
                    ++res.gaps;
                    std::printf("grid %d: pixel %d,%d written %d times, reference %d (seed %u)\n", iter, x, y, c,
                                int(ref), seed);
                }
            }
    }
    return res;
}

} // namespace

TEST(GeometryPipeline, NearClippedGridsAreWatertight) {
    // Within the far plane: cut at the near plane and the guard band only. No crack, no overlap.
    const std::uint32_t seed = geo_test::seed("GeometryPipeline.NearClippedGridsAreWatertight");
    const grid_result r = draw_random_grids(seed, 17.0, 60);
    EXPECT_EQ(r.gaps, 0) << "seed " << seed;
    EXPECT_EQ(r.overlaps, 0) << "seed " << seed;
    EXPECT_GT(r.covered, 60 * W * H / 8);
}

TEST(GeometryPipeline, FarClippedGridsHaveNoCracks) {
    // Reaching past the far plane too. No crack; near the horizon, far-cut slivers thinner than a
    // subpixel can overlap a neighbour (triangulate.hpp, "Known limit"): measured and bounded here.
    const std::uint32_t seed = geo_test::seed("GeometryPipeline.FarClippedGridsHaveNoCracks");
    const grid_result r = draw_random_grids(seed, 40.0, 60);
    EXPECT_EQ(r.gaps, 0) << "seed " << seed;
    std::printf("far-clipped grids: %ld pixels written twice of %ld covered (%.4f %%)\n", r.overlaps, r.covered,
                100.0 * double(r.overlaps) / double(r.covered));
    EXPECT_LE(r.overlaps * 1000, r.covered) << "seed " << seed;  // at most 0.1 %
}

