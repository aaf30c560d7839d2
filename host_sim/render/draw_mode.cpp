// host_sim/render/draw_mode.cpp - draw_mode: the mode switch over draw_in_mode (draw_modes.hpp), a
// function of its own per format, so callgrind can collect it (bench_shade's --toggle-collect).
#include "render/draw_modes.hpp"

namespace q3d::sim {

template <class F>
status draw_mode(const scene_setup& s, const draw_config& cfg, const mode_params& mp, framebuffer<F>& target,
                 depth_buffer* depth, vertex_caches& vc) {
    switch (mp.mode) {
    case shading_mode::flat: return draw_in_mode<shading_mode::flat>(s, cfg, mp, target, depth, vc);
    case shading_mode::gouraud: return draw_in_mode<shading_mode::gouraud>(s, cfg, mp, target, depth, vc);
    case shading_mode::phong: return draw_in_mode<shading_mode::phong>(s, cfg, mp, target, depth, vc);
    case shading_mode::combined: return draw_in_mode<shading_mode::combined>(s, cfg, mp, target, depth, vc);
    case shading_mode::adaptive: return draw_in_mode<shading_mode::adaptive>(s, cfg, mp, target, depth, vc);
    case shading_mode::rows_combined:
        return draw_in_mode<shading_mode::rows_combined>(s, cfg, mp, target, depth, vc);
    }
    return status::bad_argument;
}

#define Q3D_SIM_DRAW_MODE(F)                                                                                   \
    template status draw_mode<F>(const scene_setup&, const draw_config&, const mode_params&, framebuffer<F>&, \
                                 depth_buffer*, vertex_caches&);
Q3D_SIM_HOST_FORMATS(Q3D_SIM_DRAW_MODE)

} // namespace q3d::sim
