// host_sim/render/render_shaded_rgb565.cpp - render_shaded in RGB565 (render_shaded.hpp: one pixel format a file).
#include "render/render_shaded.hpp"

namespace q3d::sim {

template bool render_shaded<rgb565>(const scene_setup&, const render_options&, image_rgb&, std::string&);

} // namespace q3d::sim
