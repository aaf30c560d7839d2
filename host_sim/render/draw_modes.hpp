// host_sim/render/draw_modes.hpp - one frame of a scene_setup in a shading mode, through lib/.
//
// draw_mode() picks the kernel once per draw (shade::with_features on the scene's needs) and calls the
// mode's shade::draw_* with the caller's caches; the tradeoff timer and render() both use it, so the
// time measured is the time of exactly what render() draws.
#pragma once
#include <vector>

#include "q3d/shade/draw.hpp"
#include "render/render.hpp"
#include "q3d/shade/select.hpp"
#include "render/scene_setup.hpp"

namespace q3d::sim {

// Vertex caches for each varying count the modes use (mesh.vertex_count entries each).
struct vertex_caches {
    std::vector<clip_vertex<0>> c0;
    std::vector<clip_vertex<3>> c3;
    std::vector<clip_vertex<6>> c6;
    explicit vertex_caches(std::size_t n) : c0(n), c3(n), c6(n) {}
    template <int NV>
    clip_vertex<NV>* get() {
        if constexpr (NV == 0) return c0.data();
        else if constexpr (NV == 3) return c3.data();
        else return c6.data();
    }
};

struct mode_params {
    shading_mode mode = shading_mode::adaptive;
    int k = 3;
    std::uint32_t budget_q8 = 256;  // adaptive: LSB << 8
    int adaptive_k_max = 6;
};

// The lib/-side parameters of render_options (render.cpp).
mode_params mode_params_of(const render_options& o);
scene_params scene_params_of(const render_options& o);

template <class Target, class Depth>
status draw_mode(const scene_setup& s, const draw_config& cfg, const mode_params& mp, Target& target, Depth* depth,
                 vertex_caches& vc) {
    return shade::with_features(s.lt.features, [&](auto f) -> status {
        constexpr unsigned F = decltype(f)::value;
        constexpr int NV = shade::smooth_varyings<F>;
        switch (mp.mode) {
        case shading_mode::flat:
            return shade::draw_flat<F>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, vc.get<0>());
        case shading_mode::gouraud:
            return shade::draw_gouraud<F>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, vc.get<3>());
        case shading_mode::phong:
            return shade::draw_phong<F>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, vc.get<NV>());
        case shading_mode::combined:
            return shade::draw_combined<F>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, mp.k, vc.get<NV>());
        case shading_mode::adaptive:
            return shade::draw_adaptive<F>(s.mesh, s.st, cfg, s.lt, s.spec, target, depth, mp.budget_q8,
                                           mp.adaptive_k_max, vc.get<shade::adaptive_varyings<F>>());
        }
        return status::bad_argument;
    });
}

} // namespace q3d::sim
