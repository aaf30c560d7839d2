// q3d/geometry/vertex.hpp - the clip-space vertex the vertex stage hands to clipping.
//
// pos is in homogeneous clip space (q16_16 raw, conventions in q3d.hpp: visible volume
// -G*w <= x, y <= G*w (guard band), 0 <= z <= w). v[] are NV generic varyings with the range the
// rasterizer accepts (|v| <= 32767, see raster/span.hpp); clipping interpolates them linearly in clip
// space, so a new vertex's varyings stay a convex combination of the originals (never outside that range).
#pragma once
#include <cstdint>

#include "q3d/vec.hpp"

namespace q3d {

template <int NV>
struct clip_vertex {
    static_assert(NV >= 0 && NV <= 8, "at most 8 varyings");
    vec4_16 pos;
    std::int32_t v[NV > 0 ? NV : 1];
};

} // namespace q3d
