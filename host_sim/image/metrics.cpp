// host_sim/image/metrics.cpp - PSNR, per-channel max/mean absolute error, share over 1 LSB, heat map.
#include "image/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace q3d::sim {

namespace {

int abs_diff(std::uint8_t a, std::uint8_t b) { return std::abs(int(a) - int(b)); }

// The heat map's ramp: black 0, blue 1, green 2, yellow 4, red >= 8 LSB (between 4 and 8: orange).
rgb8 ramp(int e) {
    if (e <= 0) return {0, 0, 0};
    if (e == 1) return {0, 0, 255};
    if (e <= 3) return {0, 200, 0};
    if (e <= 4) return {255, 255, 0};
    if (e < 8) return {255, 140, 0};
    return {255, 0, 0};
}

} // namespace

image_error compare(const image_rgb& a, const image_rgb& b) {
    image_error r;
    if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size() || a.pixels.empty())
        return r;
    double sum[3] = {0, 0, 0}, sq = 0;
    int mx[3] = {0, 0, 0};
    std::size_t over = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const int e[3] = {abs_diff(a.pixels[i].r, b.pixels[i].r), abs_diff(a.pixels[i].g, b.pixels[i].g),
                          abs_diff(a.pixels[i].b, b.pixels[i].b)};
        for (int c = 0; c < 3; ++c) {
            sum[c] += e[c];
            sq += double(e[c]) * e[c];
            if (e[c] > mx[c]) mx[c] = e[c];
        }
        if (e[0] > 1 || e[1] > 1 || e[2] > 1) ++over;
    }
    const double n = double(a.pixels.size());
    r.r = {mx[0], sum[0] / n};
    r.g = {mx[1], sum[1] / n};
    r.b = {mx[2], sum[2] / n};
    r.max_abs = std::max(mx[0], std::max(mx[1], mx[2]));
    r.mean_abs = (sum[0] + sum[1] + sum[2]) / (3 * n);
    const double mse = sq / (3 * n);
    r.psnr_db = mse == 0 ? std::numeric_limits<double>::infinity() : 10 * std::log10(255.0 * 255.0 / mse);
    r.pct_pixels_over_1lsb = 100.0 * double(over) / n;
    return r;
}

image_rgb heatmap(const image_rgb& a, const image_rgb& b) {
    if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size()) return {};
    image_rgb h(a.width, a.height);
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const int e = std::max(abs_diff(a.pixels[i].r, b.pixels[i].r),
                               std::max(abs_diff(a.pixels[i].g, b.pixels[i].g), abs_diff(a.pixels[i].b, b.pixels[i].b)));
        h.pixels[i] = ramp(e);
    }
    return h;
}

} // namespace q3d::sim
