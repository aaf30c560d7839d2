// apps/q3d-sim/png_out.hpp - write a render result as the PNG kind its format calls for.
#pragma once
#include <string>

#include "image/image.hpp"
#include "render/render.hpp"

namespace q3d::sim {

// gray8 renders (and the depth view) are written as 8-bit gray PNGs, everything else as RGB888.
bool write_render_png(const std::string& path, const image_rgb& img, bool as_gray, std::string& err);
// Whether the options produce an image whose three channels are equal.
bool is_gray_output(const render_options& o);
// An RGB image's red channel as a gray image (used when all channels are equal).
image_gray to_gray(const image_rgb& img);

} // namespace q3d::sim
