// apps/q3d-sim/contact_sheet.hpp - many frames as thumbnails on one image (animate's overview).
#pragma once
#include "image/image.hpp"

namespace q3d::sim {

// A grid of ceil(sqrt(N)) columns. Frames are shrunk by the smallest integer factor that keeps the sheet
// within max_sheet_side pixels (box filter, rounded to nearest), with a 2-pixel gray gutter.
class contact_sheet {
public:
    static constexpr int max_sheet_side = 2048;
    contact_sheet(int frames, int frame_width, int frame_height);
    void place(int index, const image_rgb& frame);
    const image_rgb& image() const { return sheet_; }

private:
    int columns_ = 1, factor_ = 1, cell_w_ = 1, cell_h_ = 1;
    image_rgb sheet_;
};

} // namespace q3d::sim
