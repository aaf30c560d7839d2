// apps/q3d-sim/contact_sheet.cpp - many frames as thumbnails on one image.
#include "contact_sheet.hpp"

#include <algorithm>

namespace q3d::sim {

namespace {
constexpr int gutter = 2;
constexpr rgb8 gutter_colour = {64, 64, 64};
} // namespace

contact_sheet::contact_sheet(int frames, int frame_width, int frame_height) {
    while (columns_ * columns_ < frames) ++columns_;
    const int rows = (frames + columns_ - 1) / columns_;
    const int largest = std::max(columns_ * frame_width, rows * frame_height);
    factor_ = 1;
    while (largest / factor_ + gutter * (columns_ + 1) > max_sheet_side && factor_ < frame_width) ++factor_;
    cell_w_ = std::max(1, frame_width / factor_);
    cell_h_ = std::max(1, frame_height / factor_);
    sheet_ = image_rgb(gutter + columns_ * (cell_w_ + gutter), gutter + rows * (cell_h_ + gutter), gutter_colour);
}

void contact_sheet::place(int index, const image_rgb& frame) {
    if (frame.width <= 0 || frame.height <= 0) return;
    const int ox = gutter + (index % columns_) * (cell_w_ + gutter);
    const int oy = gutter + (index / columns_) * (cell_h_ + gutter);
    const int n = factor_ * factor_;
    for (int y = 0; y < cell_h_; ++y)
        for (int x = 0; x < cell_w_; ++x) {
            int sum[3] = {0, 0, 0};
            for (int dy = 0; dy < factor_; ++dy)
                for (int dx = 0; dx < factor_; ++dx) {
                    const int fx = std::min(frame.width - 1, x * factor_ + dx);
                    const int fy = std::min(frame.height - 1, y * factor_ + dy);
                    const rgb8 c = frame.at(fx, fy);
                    sum[0] += c.r;
                    sum[1] += c.g;
                    sum[2] += c.b;
                }
            sheet_.at(ox + x, oy + y) = {static_cast<std::uint8_t>((sum[0] + n / 2) / n),
                                         static_cast<std::uint8_t>((sum[1] + n / 2) / n),
                                         static_cast<std::uint8_t>((sum[2] + n / 2) / n)};
        }
}

} // namespace q3d::sim
