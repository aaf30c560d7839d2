// bench/m0/bench_modes.hpp - the shading modes a benchmark program links, and one frame's draw call.
//
// Each program is built for one mode (M0_BENCH_MODE = 0 flat .. 4 adaptive) so its code holds only
// that mode's kernel, as a firmware with one mode would; M0_BENCH_MODE 5 links all five, chosen at run
// time (the size table's "all modes" program). The feature set is the scene's, fixed at compile time
// (feature_specular), unless M0_BENCH_RUNTIME_FEATURES: then shade::with_features picks it per draw and
// all 8 feature sets are linked.
//
// Every draw gets caller-owned vertex memory (vertex_memory.hpp); vertex_bytes() tells what a mode needs.
#pragma once
#include <cstdint>

#include "bench_scene.hpp"
#include "vertex_memory.hpp"
#include "q3d/shade/draw.hpp"
#include "q3d/shade/select.hpp"

#ifndef M0_BENCH_MODE
#error "M0_BENCH_MODE: 0 flat, 1 gouraud, 2 phong, 3 combined, 4 adaptive, 5 all"
#endif

namespace m0bench {

enum class mode : int { flat, gouraud, phong, combined, adaptive, all };
inline constexpr mode program_mode = static_cast<mode>(M0_BENCH_MODE);
inline constexpr const char* mode_names[] = {"flat", "gouraud", "phong", "combined", "adaptive", "all"};

[[nodiscard]] constexpr bool linked(mode m) { return program_mode == m || program_mode == mode::all; }

// One row of the benchmark: k for combined, the budget (LSB << 8) for adaptive, 0 band lines = full frame.
struct row {
    int scene;
    mode shading;
    int k;
    std::uint32_t budget_q8;
    int band_lines;
};

// Varyings per vertex of a mode's vertex stage (draw.hpp).
template <unsigned F>
[[nodiscard]] constexpr int varyings(mode m) {
    return m == mode::flat ? 0 : m == mode::gouraud ? q3d::shade::gouraud_varyings : q3d::shade::smooth_varyings<F>;
}

// Bytes of vertex memory per mesh vertex for mode m (the scene's features).
[[nodiscard]] constexpr std::uint32_t vertex_bytes(mode m) { return entry_bytes(varyings<scene_features>(m)); }

// Per vertex, the largest entry this program can need.
[[nodiscard]] constexpr std::uint32_t pool_vertex_bytes() {
#if defined(M0_BENCH_RUNTIME_FEATURES)
    return entry_bytes(6);
#else
    std::uint32_t b = 0;
    for (int m = 0; m < int(mode::all); ++m)
        if (linked(mode(m)) && vertex_bytes(mode(m)) > b) b = vertex_bytes(mode(m));
    return b;
#endif
}

template <unsigned F, class Target, class Depth>
q3d::status draw_with(const bench_scene& s, const q3d::draw_config& cfg, const row& r, Target& t, Depth* d,
                      vertex_memory& vm) {
    namespace sh = q3d::shade;
    constexpr int nv = sh::smooth_varyings<F>;
    if constexpr (linked(mode::flat))
        if (r.shading == mode::flat) return sh::draw_flat<F>(s.mesh, s.st, cfg, s.lt, s.spec, t, d, vm.get<0>());
    if constexpr (linked(mode::gouraud))
        if (r.shading == mode::gouraud)
            return sh::draw_gouraud<F>(s.mesh, s.st, cfg, s.lt, s.spec, t, d, vm.get<sh::gouraud_varyings>());
    if constexpr (linked(mode::phong))
        if (r.shading == mode::phong) return sh::draw_phong<F>(s.mesh, s.st, cfg, s.lt, s.spec, t, d, vm.get<nv>());
    if constexpr (linked(mode::combined))
        if (r.shading == mode::combined)
            return sh::draw_combined<F>(s.mesh, s.st, cfg, s.lt, s.spec, t, d, r.k, vm.get<nv>());
    if constexpr (linked(mode::adaptive))
        if (r.shading == mode::adaptive)
            return sh::draw_adaptive<F>(s.mesh, s.st, cfg, s.lt, s.spec, t, d, r.budget_q8, 6, vm.get<nv>());
    return q3d::status::bad_argument;
}

template <class Target, class Depth>
q3d::status draw(const bench_scene& s, const q3d::draw_config& cfg, const row& r, Target& t, Depth* d,
                 vertex_memory& vm) {
#if defined(M0_BENCH_RUNTIME_FEATURES)
    return q3d::shade::with_features(s.lt.features, [&](auto f) {
        return draw_with<decltype(f)::value>(s, cfg, r, t, d, vm);
    });
#else
    return draw_with<scene_features>(s, cfg, r, t, d, vm);
#endif
}

} // namespace m0bench
