// Compare the rasterizer's coverage of one triangle with the reference over a clip rect.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>

#include "q3d/raster/rasterize.hpp"
#include "raster_support.hpp"

namespace raster_test {

struct coverage_result {
    long mismatches = 0;   // pixels covered by one of rasterizer / reference only
    long covered = 0;      // pixels the rasterizer covered
    bool order_ok = true;  // rows strictly increasing, spans non-empty and inside the clip
};

// One path of the set-up (raster_config::wide_setup) against the reference.
inline coverage_result compare_coverage_path(pt a, pt b, pt c, int sub_bits, q3d::rect clip, q3d::cull_mode cull,
                                             bool wide_setup) {
    mock_target<> m(clip);
    coverage_result r;
    q3d::raster_config cfg;
    cfg.sub_bits = sub_bits;
    cfg.clip = clip;
    cfg.cull = cull;
    cfg.wide_setup = wide_setup;
    int last_y = clip.y0 - 1;
    const q3d::status st = q3d::rasterize_triangle(sv(a.x, a.y), sv(b.x, b.y), sv(c.x, c.y), cfg,
                                                   [&](const q3d::span<0>& s) {
        if (s.y <= last_y || s.x0 >= s.x1 || s.x0 < clip.x0 || s.x1 > clip.x1 || s.y < clip.y0 || s.y >= clip.y1)
            r.order_ok = false;
        last_y = s.y;
        m.fill_span(s.x0, s.y, s.x1 - s.x0, q3d::gray8{1});
    });
    EXPECT_EQ(st, q3d::status::ok);
    // The reference is evaluated over the clip around the triangle's bounding box; any write outside
    // that box shows up as writes not counted below.
    const std::int64_t sh = sub_bits;
    auto lo = [&](std::int64_t v) { return static_cast<int>(std::max<std::int64_t>(v >> sh, -(1 << 30)) - 1); };
    auto hi = [&](std::int64_t v) { return static_cast<int>(std::min<std::int64_t>(v >> sh, 1 << 30) + 2); };
    const q3d::rect box = q3d::intersect(clip, q3d::rect{lo(std::min({a.x, b.x, c.x})), lo(std::min({a.y, b.y, c.y})),
                                                         hi(std::max({a.x, b.x, c.x})), hi(std::max({a.y, b.y, c.y}))});
    for (int y = box.y0; y < box.y1; ++y)
        for (int x = box.x0; x < box.x1; ++x) {
            const int got = m.at(x, y);
            const bool want = ref_covered(a, b, c, sub_bits, x, y);
            if (got > 1) r.order_ok = false;
            if ((got == 1) != want) ++r.mismatches;
            r.covered += got;
        }
    if (r.covered != m.writes) r.mismatches += m.writes - r.covered;
    return r;
}

// Both set-up paths must match the reference: the 32-bit one (taken where setup_fits32 allows) and
// the 64-bit one forced for every triangle. Mismatches add up; covered is the automatic path's.
inline coverage_result compare_coverage(pt a, pt b, pt c, int sub_bits, q3d::rect clip,
                                        q3d::cull_mode cull = q3d::cull_mode::none) {
    coverage_result r = compare_coverage_path(a, b, c, sub_bits, clip, cull, false);
    const coverage_result wide = compare_coverage_path(a, b, c, sub_bits, clip, cull, true);
    r.mismatches += wide.mismatches + (wide.covered != r.covered);
    r.order_ok = r.order_ok && wide.order_ok;
    return r;
}

inline std::string describe(pt a, pt b, pt c, int sub_bits) {
    return "triangle (" + std::to_string(a.x) + "," + std::to_string(a.y) + ") (" + std::to_string(b.x) + "," +
           std::to_string(b.y) + ") (" + std::to_string(c.x) + "," + std::to_string(c.y) + ") sub_bits " +
           std::to_string(sub_bits);
}

} // namespace raster_test
