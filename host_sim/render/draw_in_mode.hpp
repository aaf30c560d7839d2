// host_sim/render/draw_in_mode.hpp - the definition of draw_in_mode (draw_modes.hpp), included only by
// the five draw_mode_<mode>.cpp that instantiate it: one mode's kernels for every feature set the
// scene may need (shade::with_features) and every format of Q3D_SIM_HOST_FORMATS.
#pragma once
#include "render/draw_modes.hpp"
#include "q3d/shade/select.hpp"

namespace q3d::sim {

template <shading_mode M, class F>
status draw_in_mode(const scene_setup& s, const draw_config& cfg, const mode_params& mp, framebuffer<F>& target,
                    depth_buffer* depth, vertex_caches& vc) {
    return shade::with_features(s.lt.features, [&](auto f) -> status {
        constexpr unsigned Features = decltype(f)::value;
        constexpr int NV = shade::smooth_varyings<Features>;
        if constexpr (M == shading_mode::flat) {
            return shade::draw_flat<Features>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, vc.get<0>());
        } else if constexpr (M == shading_mode::gouraud) {
            return shade::draw_gouraud<Features>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, vc.get<3>());
        } else if constexpr (M == shading_mode::phong) {
            return shade::draw_phong<Features>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, vc.get<NV>());
        } else if constexpr (M == shading_mode::combined) {
            return shade::draw_combined<Features>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, mp.k,
                                                  vc.get<NV>());
        } else if constexpr (M == shading_mode::rows_combined) {
            shade::rows_buffer& rows = vc.rows_for(target.width(), target.height(), s.mesh.triangle_count);
            return shade::draw_rows_combined<Features>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, rows, mp.k,
                                                       vc.get<3>());
        } else {
            return shade::draw_adaptive<Features>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, mp.budget_q8,
                                                  mp.adaptive_k_max, vc.get<shade::adaptive_varyings<Features>>());
        }
    });
}

} // namespace q3d::sim

// Instantiates draw_in_mode<shading_mode::MODE, F> for every F of Q3D_SIM_HOST_FORMATS.
#define Q3D_SIM_DRAW_IN_MODE_FOR(MODE, F)                                                                        \
    template status draw_in_mode<shading_mode::MODE, F>(const scene_setup&, const draw_config&, const mode_params&, \
                                                        framebuffer<F>&, depth_buffer*, vertex_caches&);
#define Q3D_SIM_DRAW_IN_MODE_FLAT(F) Q3D_SIM_DRAW_IN_MODE_FOR(flat, F)
#define Q3D_SIM_DRAW_IN_MODE_GOURAUD(F) Q3D_SIM_DRAW_IN_MODE_FOR(gouraud, F)
#define Q3D_SIM_DRAW_IN_MODE_PHONG(F) Q3D_SIM_DRAW_IN_MODE_FOR(phong, F)
#define Q3D_SIM_DRAW_IN_MODE_COMBINED(F) Q3D_SIM_DRAW_IN_MODE_FOR(combined, F)
#define Q3D_SIM_DRAW_IN_MODE_ADAPTIVE(F) Q3D_SIM_DRAW_IN_MODE_FOR(adaptive, F)
#define Q3D_SIM_DRAW_IN_MODE_ROWS_COMBINED(F) Q3D_SIM_DRAW_IN_MODE_FOR(rows_combined, F)
