// host_sim/scenes/assets.hpp - files embedded into q3d_host at build time (host_sim/assets/embed.cmake),
// so an installed q3d-sim needs no data files. Each array ends with a zero byte that _size leaves out.
#pragma once
#include <cstddef>

namespace q3d::sim::assets {

extern const unsigned char bunny_obj[];
extern const std::size_t bunny_obj_size;

} // namespace q3d::sim::assets
