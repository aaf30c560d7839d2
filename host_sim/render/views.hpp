// host_sim/render/views.hpp - the diagnostic views of render(): overdraw, depth, normals.
#pragma once
#include <string>

#include "image/image.hpp"
#include "render/scene_setup.hpp"

namespace q3d::sim {

// Fragments stored per pixel (depth test passed), saturated at 255.
bool render_overdraw_view(const scene_setup& s, image_gray& out, std::string& err);
// Covered pixels: 255 - (depth >> 8) (near is bright, never 0); uncovered 0.
bool render_depth_view(const scene_setup& s, image_gray& out, std::string& err);
// The interpolated, normalised view-space normal as colour: round((n + 1) * 127.5) per channel.
bool render_normals_view(const scene_setup& s, image_rgb& out, std::string& err);

image_rgb gray_to_rgb(const image_gray& g);

} // namespace q3d::sim
