// Shared helpers of the geometry tests: double conversions, a mock span sink that checks every span
// against the clip rectangle and counts writes per pixel, and a double-precision coverage reference
// for clip-space triangles that shares no code with the library.
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "q3d/geometry/pipeline.hpp"

namespace geo_test {

inline double to_d(q3d::q16_16 v) { return v.raw() / 65536.0; }
inline q3d::q16_16 q16(double v) { return q3d::q16_16::from_raw(static_cast<std::int32_t>(std::llround(v * 65536.0))); }
inline q3d::vec3_16 v3(double x, double y, double z) { return {q16(x), q16(y), q16(z)}; }
inline q3d::vec4_16 v4(double x, double y, double z, double w) { return {q16(x), q16(y), q16(z), q16(w)}; }

using dmat4 = std::array<std::array<double, 4>, 4>;
inline dmat4 to_d(const q3d::mat4& m) {
    dmat4 r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i][j] = to_d(m.m[i][j]);
    return r;
}

// Records spans: fails the test on a span outside `clip` (or empty), counts writes per frame pixel.
struct span_sink {
    int width = 0, height = 0;
    q3d::rect clip;
    std::vector<int> count;
    long spans = 0, bad = 0;
    span_sink(int w, int h, q3d::rect c) : width(w), height(h), clip(c), count(static_cast<size_t>(w * h), 0) {}
    span_sink(int w, int h) : span_sink(w, h, q3d::rect{0, 0, w, h}) {}

    template <int NV>
    void operator()(const q3d::span<NV>& s) {
        ++spans;
        const bool inside = s.x0 < s.x1 && s.y >= clip.y0 && s.y < clip.y1 && s.x0 >= clip.x0 && s.x1 <= clip.x1;
        EXPECT_TRUE(inside) << "span y=" << s.y << " [" << s.x0 << ", " << s.x1 << ") outside the clip rect";
        if (!inside) {
            ++bad;
            return;
        }
        for (int x = s.x0; x < s.x1; ++x) ++count[static_cast<size_t>(s.y * width + x)];
    }
    [[nodiscard]] int at(int x, int y) const { return count[static_cast<size_t>(y * width + x)]; }
    [[nodiscard]] long covered() const {
        long n = 0;
        for (int c : count) n += c > 0;
        return n;
    }
    [[nodiscard]] int max_count() const {
        int m = 0;
        for (int c : count) m = c > m ? c : m;
        return m;
    }
};

// A clip-space triangle in doubles.
struct dtri {
    double p[3][4];
};

template <int NV>
inline dtri to_dtri(const q3d::clip_vertex<NV>* v) {
    dtri t{};
    for (int i = 0; i < 3; ++i) {
        t.p[i][0] = to_d(v[i].pos.x);
        t.p[i][1] = to_d(v[i].pos.y);
        t.p[i][2] = to_d(v[i].pos.z);
        t.p[i][3] = to_d(v[i].pos.w);
    }
    return t;
}

// Is the frame point (sx, sy) covered by triangle t seen through viewport vp? The line of clip points
// projecting there is {(nx w, ny w, z, w)}; the point of the triangle's plane on it has barycentrics
// with sum a_i (x_i - nx w_i) = 0, sum a_i (y_i - ny w_i) = 0, sum a_i = 1. Covered when all a_i >= 0,
// w > 0 and 0 <= z <= w there.
inline bool covers(const dtri& t, const q3d::viewport& vp, double sx, double sy) {
    const double nx = (sx - vp.x) / vp.width * 2.0 - 1.0;
    const double ny = 1.0 - (sy - vp.y) / vp.height * 2.0;
    double r0[3], r1[3];
    for (int i = 0; i < 3; ++i) {
        r0[i] = t.p[i][0] - nx * t.p[i][3];
        r1[i] = t.p[i][1] - ny * t.p[i][3];
    }
    // Solve [r0; r1; 1 1 1] a = [0 0 1] by Cramer's rule.
    const double det = r0[0] * (r1[1] - r1[2]) - r0[1] * (r1[0] - r1[2]) + r0[2] * (r1[0] - r1[1]);
    if (std::fabs(det) < 1e-300) return false;
    const double a0 = (r0[1] * r1[2] - r0[2] * r1[1]) / det;
    const double a1 = (r0[2] * r1[0] - r0[0] * r1[2]) / det;
    const double a2 = (r0[0] * r1[1] - r0[1] * r1[0]) / det;
    if (a0 < 0 || a1 < 0 || a2 < 0) return false;
    const double w = a0 * t.p[0][3] + a1 * t.p[1][3] + a2 * t.p[2][3];
    const double z = a0 * t.p[0][2] + a1 * t.p[1][2] + a2 * t.p[2][2];
    return w > 0 && z >= 0 && z <= w;
}

// The visible part of t on screen (frame pixels), clipped in double against 0 <= z <= w.
inline std::vector<std::array<double, 2>> visible_polygon(const dtri& t, const q3d::viewport& vp) {
    std::vector<std::array<double, 4>> poly;
    for (const auto& p : t.p) poly.push_back({p[0], p[1], p[2], p[3]});
    const double planes[2][4] = {{0, 0, 1, 0}, {0, 0, -1, 1}};
    for (const auto& pl : planes) {
        std::vector<std::array<double, 4>> out;
        const size_t n = poly.size();
        for (size_t i = 0; i < n; ++i) {
            const auto& a = poly[i];
            const auto& b = poly[(i + 1) % n];
            double da = 0, db = 0;
            for (int k = 0; k < 4; ++k) {
                da += pl[k] * a[k];
                db += pl[k] * b[k];
            }
            if (da >= 0) out.push_back(a);
            if ((da >= 0) != (db >= 0)) {
                const double u = da / (da - db);
                std::array<double, 4> c{};
                for (int k = 0; k < 4; ++k) c[k] = a[k] + u * (b[k] - a[k]);
                out.push_back(c);
            }
        }
        poly = out;
    }
    std::vector<std::array<double, 2>> scr;
    for (const auto& v : poly) {
        if (v[3] <= 0) continue;
        scr.push_back({vp.x + (v[0] / v[3] + 1.0) * vp.width / 2.0, vp.y + (1.0 - v[1] / v[3]) * vp.height / 2.0});
    }
    return scr;
}

// Distance from (x, y) to the polygon's boundary.
inline double boundary_distance(const std::vector<std::array<double, 2>>& poly, double x, double y) {
    double best = 1e300;
    for (size_t i = 0; i < poly.size(); ++i) {
        const auto& a = poly[i];
        const auto& b = poly[(i + 1) % poly.size()];
        const double ex = b[0] - a[0], ey = b[1] - a[1], len2 = ex * ex + ey * ey;
        double u = len2 > 0 ? ((x - a[0]) * ex + (y - a[1]) * ey) / len2 : 0.0;
        u = u < 0 ? 0 : (u > 1 ? 1 : u);
        const double dx = a[0] + u * ex - x, dy = a[1] + u * ey - y;
        best = std::fmin(best, std::sqrt(dx * dx + dy * dy));
    }
    return best;
}

// Compares a sink's coverage of one triangle against the reference at pixel centres. A mismatch counts
// only when the centre lies farther than `margin` pixels from the boundary of the exact visible region
// (closer than that, subpixel rounding legitimately decides). Pixels outside `clip` must be untouched,
// and no pixel may be written twice. Returns the number of such mismatches.
inline long coverage_mismatches(const span_sink& s, const dtri& t, const q3d::viewport& vp, const q3d::rect& clip,
                                double margin, long* reference_covered = nullptr) {
    const auto poly = visible_polygon(t, vp);
    long bad = 0, ref_n = 0;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const double cx = x + 0.5, cy = y + 0.5;
            const bool in_clip = clip.contains(x, y);
            const bool ref = in_clip && covers(t, vp, cx, cy);
            ref_n += ref;
            const bool got = s.at(x, y) > 0;
            if (s.at(x, y) > 1) ++bad;  // one triangle (its clipped fan) never writes a pixel twice
            if (ref == got) continue;
            if (!in_clip || poly.size() < 3 || boundary_distance(poly, cx, cy) > margin) {
                ++bad;
                if (bad < 5) ADD_FAILURE() << "pixel " << x << "," << y << " ref " << ref << " got " << got;
            }
        }
    if (reference_covered) *reference_covered = ref_n;
    return bad;
}

// Draws clip-space triangles given directly (no mesh positions): vertex i is verts[i].
template <int NV, class Sink>
q3d::status draw_clip_triangles(const std::vector<q3d::clip_vertex<NV>>& verts, const std::vector<std::uint16_t>& idx,
                                const q3d::draw_config& cfg, Sink& sink, bool use_cache = false) {
    q3d::mesh m{};
    m.indices = idx.data();
    m.vertex_count = static_cast<std::uint32_t>(verts.size());
    m.triangle_count = static_cast<std::uint32_t>(idx.size() / 3);
    std::vector<q3d::clip_vertex<NV>> cache(verts.size());
    return q3d::draw_indexed<NV>(
        m, cfg, [&](std::uint32_t i) { return verts[i]; }, q3d::accept_all{}, sink,
        use_cache ? cache.data() : nullptr);
}

inline q3d::draw_config make_config(int w, int h, q3d::cull_mode cull = q3d::cull_mode::none, int sub_bits = 4) {
    q3d::draw_config cfg{};
    cfg.raster.sub_bits = sub_bits;
    cfg.raster.clip = q3d::rect{0, 0, w, h};
    cfg.raster.cull = cull;
    cfg.width = w;
    cfg.height = h;
    return cfg;
}

} // namespace geo_test
