// q3d/depth.hpp - the optional 16-bit depth buffer.
//
// depth_buffer is a view over caller-owned uint16_t with the same row and band geometry as
// framebuffer (target.hpp): it holds rows [y0, y0 + height) of a frame `width` pixels wide, so a band
// renderer moves y0 from band to band exactly as it does for the colour band. no_depth is an empty
// type: a shader templated on it compiles the depth test away, and a scene without depth pays nothing.
//
// Convention: smaller is nearer; 0 is the near plane, 65535 the far plane (mapping by the geometry
// stage). A fragment passes when its depth is strictly smaller than the stored value, so clear() to
// 0xFFFF (the default) lets everything nearer than the far plane pass.
// Precision: stored values are 16-bit integers. Along spans the rasterizer carries depth as 16.16; at a
// pixel centre it is never below the exact plane value and at most (2 + ex + ey) * 2^-16 above it, ex and
// ey the triangle's bounding-box size in pixels (raster/plane.hpp): under 0.5 units over the whole
// supported range, so the integer a shader stores (z >> 16) is the exact depth rounded down, or one more.
#pragma once
#include <cstdint>

#include "q3d/status.hpp"
#include "q3d/target.hpp"

namespace q3d {

struct no_depth {};

// The depth buffer: a row_view (target.hpp) of 16-bit depths.
class depth_buffer : public row_view<std::uint16_t> {
public:
    using row_view<std::uint16_t>::row_view;

    // Sets every entry of the view (all rows, `width` entries each) to `value`, a word at a time
    // (detail::fill16). No-op on an invalid view.
    void clear(std::uint16_t value = 0xFFFF) {
        if (validate() != status::ok) return;
        for (int y = origin_y(); y < origin_y() + height(); ++y) detail::fill16(row(y), width(), value, value);
    }
};

} // namespace q3d
