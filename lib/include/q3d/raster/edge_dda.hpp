// q3d/raster/edge_dda.hpp - the exact per-row crossing of one triangle edge.
//
// For an edge from P (upper) to Q (lower), dy = Q.y - P.y > 0, and the row y whose pixel centres lie at
// py = y*S + S/2 (subpixel units, S = 2^N), the line crosses at xs = P.x + dx*(py - P.y)/dy. The first
// pixel whose centre is at or right of the crossing is
//     x(y) = ceil((xs - S/2) / S) = floor(m / D),  m = dy*(P.x - S/2) + dx*(py - P.y) + D - 1,  D = dy*S.
// A span is [x(left edge), x(right edge)): a centre exactly on a left edge is inside, on a right edge
// outside - the left half of the top-left rule (the top half is the half-open row range, rasterize.hpp).
//
// init() evaluates m for a given row with 64-bit products and one 64-bit division (per triangle or band
// start). step() moves one row down with 32-bit additions only: m grows by dx*S = dq*D + dr with
// 0 <= dr < D, so x += dq and the remainder r (0 <= r < D) carries at most once.
// Bounds: |P|, |Q| <= (R+1)*S with 2w + N <= 30 give dy <= 2^(w+2+N) and D <= 2^(w+2+2N) <= 2^29
// (N = 8, w = 11), so r + dr < 2^30 fits int32; x stays within the edge's x extent (|x| <= R + 2) on
// the rows where the edge is used.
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
    constexpr void init(std::int64_t px, std::int64_t py, std::int64_t qx, std::int64_t qy, std::int64_t row,
                        int sub_bits) {
        const std::int64_t s = std::int64_t(1) << sub_bits, half = s / 2;
        const std::int64_t dy = qy - py, dx = qx - px, d = dy * s;
        const std::int64_t t = row * s + half - py;
        const std::int64_t m = dy * (px - half) + dx * t + d - 1;
        const std::int64_t q = floor_div(m, d);
        const std::int64_t step_q = floor_div(dx, dy);
        x = static_cast<std::int32_t>(q);
        r = static_cast<std::int32_t>(m - q * d);
        dq = static_cast<std::int32_t>(step_q);
        dr = static_cast<std::int32_t>((dx - step_q * dy) * s);
        den = static_cast<std::int32_t>(d);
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
