// q3d/raster/edge_dda.hpp - the exact per-row crossing of one triangle edge.
//
// For an edge from P (upper) to Q (lower), dy = Q.y - P.y > 0, and the row y whose pixel centres lie at
// py = y*S + S/2 (subpixel units, S = 2^N), the line crosses at xs = P.x + dx*(py - P.y)/dy. The first
// pixel whose centre is at or right of the crossing is
//     x(y) = ceil((xs - S/2) / S) = floor(m / D),  m = dy*(P.x - S/2) + dx*(py - P.y) + D - 1,  D = dy*S.
// A span is [x(left edge), x(right edge)): a centre exactly on a left edge is inside, on a right edge
// outside - the left half of the top-left rule (the top half is the half-open row range, rasterize.hpp).
//
// init() splits P.x - S/2 = S*P' + p (P' = its floor in pixels, 0 <= p < S), so that
//     x(y) = P' + floor(m' / D),  m' = dy*p + dx*(py - P.y) + D - 1,
// which keeps the absolute position out of every product: |m'| < ex*ey + 2*ey*S with ex, ey the
// triangle's bounding-box size in subpixels (py lies inside the triangle's rows). Wide = int32_t takes
// 32-bit products and one 32-bit division (exact when ex*ey + 2*ey*S < 2^31: setup_fits32 in
// rasterize.hpp guarantees it); Wide = int64_t is the same formula in 64 bits for any supported
// triangle. Both give the same x and r. step() moves one row down with 32-bit additions only: m grows
// by dx*S = dq*D + dr with 0 <= dr < D, so x += dq and the remainder r (0 <= r < D) carries at most once.
// Bounds: |P|, |Q| <= (R+1)*S with 2w + N <= 30 give dy <= 2^(w+2+N) and D <= 2^(w+2+2N) <= 2^29
// (N = 8, w = 11), so r + dr < 2^30 fits int32, and floor(dx / dy) is a 32-bit division; x stays
// within the edge's x extent (|x| <= R + 2) on the rows where the edge is used.
#pragma once
#include <cstdint>

#include "q3d/raster/int_math.hpp"

namespace q3d::detail {

struct edge_dda {
    std::int32_t x = 0;    // first pixel at or right of the crossing on the current row
    std::int32_t r = 0;    // remainder of m, 0 <= r < den
    std::int32_t dq = 0;   // whole pixels per row: floor(dx / dy)
    std::int32_t dr = 0;   // remainder step, 0 <= dr < den
    std::int32_t den = 1;  // D = dy * S

    // Edge (px, py) -> (qx, qy) with qy > py, positioned on pixel row `row`. Per-triangle cost.
    template <class Wide>
    constexpr void init(std::int32_t px, std::int32_t py, std::int32_t qx, std::int32_t qy, std::int32_t row,
                        int sub_bits) {
        const std::int32_t s = std::int32_t(1) << sub_bits, half = s / 2;
        const std::int32_t dy = qy - py, dx = qx - px, d = dy * s;
        const std::int32_t hx = px - half;
        const std::int32_t p = hx & (s - 1);  // hx - S * floor(hx / S)
        const Wide t = Wide(row) * s + half - py;
        const Wide m = Wide(dy) * p + Wide(dx) * t + (d - 1);
        const auto qr = floor_divmod(m, Wide(d));
        x = (hx >> sub_bits) + static_cast<std::int32_t>(qr.q);  // arithmetic shift (fixed.hpp)
        r = static_cast<std::int32_t>(qr.r);
        const auto step = floor_divmod(dx, dy);
        dq = step.q;
        dr = step.r * s;
        den = d;
    }
    // One row down: 32-bit additions and one compare (per row).
    constexpr void step() {
        x += dq;
        r += dr;
        if (r >= den) {
            r -= den;
            ++x;
        }
    }
};

} // namespace q3d::detail
