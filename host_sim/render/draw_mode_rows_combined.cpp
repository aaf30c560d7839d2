// host_sim/render/draw_mode_rows_combined.cpp - the rows kernels for every host pixel format (draw_in_mode.hpp).
#include "render/draw_in_mode.hpp"

namespace q3d::sim {

Q3D_SIM_HOST_FORMATS(Q3D_SIM_DRAW_IN_MODE_ROWS_COMBINED)

} // namespace q3d::sim
