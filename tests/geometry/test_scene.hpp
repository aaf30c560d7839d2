// The small perspective scene shared by the draw-loop tests: a 64x48 viewport and view-space points
// taken to clip space in double with the library's conventions (depth 0..W), rounded to q16_16.
#pragma once
#include "geo_support.hpp"
#include "q3d/geometry/vertex.hpp"

namespace geo_test {

inline constexpr int W = 64, H = 48;
inline constexpr double near_d = 0.5, far_d = 30.0, focal = 1.5;

// View space -> clip space with the library's conventions (depth 0..W), in double, rounded to q16_16.
inline q3d::clip_vertex<1> view_point(double x, double y, double z, std::int32_t varying = 0) {
    const double a = -far_d / (far_d - near_d), b = -far_d * near_d / (far_d - near_d);
    q3d::clip_vertex<1> v{};
    v.pos = v4(focal * H / W * x, focal * y, a * z + b, -z);
    v.v[0] = varying;
    return v;
}

} // namespace geo_test
