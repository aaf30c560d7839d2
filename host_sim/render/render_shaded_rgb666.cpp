// host_sim/render/render_shaded_rgb666.cpp - render_shaded in RGB666 (render_shaded.hpp: one pixel format a file).
#include "render/render_shaded.hpp"

namespace q3d::sim {

template bool render_shaded<rgb666>(const scene_setup&, const render_options&, image_rgb&, std::string&);

} // namespace q3d::sim
