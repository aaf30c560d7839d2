// apps/q3d-sim/png_out.cpp - write a render result as the PNG kind its format calls for.
#include "png_out.hpp"

namespace q3d::sim {

bool is_gray_output(const render_options& o) {
    return o.view == view_mode::depth || o.view == view_mode::overdraw ||
           (o.view == view_mode::shaded && o.format == pixel_format::gray8);
}

image_gray to_gray(const image_rgb& img) {
    image_gray g(img.width, img.height);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) g.pixels[i] = img.pixels[i].r;
    return g;
}

bool write_render_png(const std::string& path, const image_rgb& img, bool as_gray, std::string& err) {
    return as_gray ? write_png(path, to_gray(img), err) : write_png(path, img, err);
}

} // namespace q3d::sim
