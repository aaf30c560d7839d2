// host_sim/scenes/teapot_data.hpp - Newell's teapot patch data (teapot_data.cpp).
#pragma once

namespace q3d::sim::teapot {

extern const double control_points[306][3];   // x, y, z with z up
extern const unsigned short patches[32][16];  // 0-based indices into control_points, 4 rows of 4

} // namespace q3d::sim::teapot
