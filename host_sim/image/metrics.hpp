// host_sim/image/metrics.hpp - image comparison in LSB of 8-bit channels.
#pragma once
#include "image/image.hpp"

namespace q3d::sim {

struct channel_error {
    int max_abs = 0;
    double mean_abs = 0.0;
};

struct image_error {
    double psnr_db = 0.0;         // over all channels; +inf (std::numeric_limits) when identical
    int max_abs = 0;              // over all channels
    double mean_abs = 0.0;        // over all channels and pixels
    channel_error r, g, b;
    double pct_pixels_over_1lsb = 0.0;  // share (0..100) of pixels with any channel off by more than 1
};

// a and b must have the same size (the caller checks; sizes differing gives a zeroed result).
image_error compare(const image_rgb& a, const image_rgb& b);
// Per-pixel max channel error mapped to a colour ramp (black 0, blue 1, green 2, yellow 4, red >= 8 LSB).
image_rgb heatmap(const image_rgb& a, const image_rgb& b);

} // namespace q3d::sim
