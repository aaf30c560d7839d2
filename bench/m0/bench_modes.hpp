// bench/m0/bench_modes.hpp - the shading modes a benchmark program links, and one frame's draw call.
//
// Each program is built for one mode (M0_BENCH_MODE = 0 flat .. 4 adaptive, 6 rows_combined) so its
// code holds only that mode's kernel, as a firmware with one mode would; M0_BENCH_MODE 5 links the five
// per-triangle modes, chosen at run time (the size table's "all modes" program). The feature set is the scene's, fixed at compile time
// (feature_specular), unless M0_BENCH_RUNTIME_FEATURES: then shade::with_features picks it per draw and
// all 16 feature sets are linked.
//
// Every draw goes through the front door, q3d::draw<Mode, Features>(scene, ...) (q3d/scene.hpp), with
// the caller-owned memory of its fast path (scene_memory, m0_bench.cpp); vertex_bytes() tells what a
// mode needs.
#pragma once
#include <cstdint>

#include "bench_scene.hpp"
#include "q3d/scene.hpp"

#ifndef M0_BENCH_MODE
#error "M0_BENCH_MODE: 0 flat, 1 gouraud, 2 phong, 3 combined, 4 adaptive, 5 all, 6 rows_combined"
#endif

namespace m0bench {

enum class mode : int { flat, gouraud, phong, combined, adaptive, all, rows_combined };
inline constexpr mode program_mode = static_cast<mode>(M0_BENCH_MODE);
inline constexpr const char* mode_names[] = {"flat", "gouraud", "phong", "combined", "adaptive", "all", "rows_combined"};
inline constexpr int mode_count = 7;

// The modes this program draws: its own, or the five before `all` in the "all modes" program.
[[nodiscard]] constexpr bool linked(mode m) {
    return m != mode::all && (program_mode == m || (program_mode == mode::all && int(m) < int(mode::all)));
}
[[nodiscard]] constexpr q3d::shading shading_of(mode m) {
    return m == mode::rows_combined ? q3d::shading::rows_combined : q3d::shading(int(m));
}

// One row of the benchmark: k for combined, the budget (LSB << 8) for adaptive, 0 band lines = full frame.
struct row {
    int scene;
    mode shading;
    int k;
    std::uint32_t budget_q8;
    int band_lines;
};

using target_type = q3d::framebuffer<q3d::rgb565>;
using depth_type = q3d::depth_buffer;

// Bytes of vertex memory per mesh vertex for mode m (the scene's features).
[[nodiscard]] constexpr std::uint32_t vertex_bytes(mode m) {
    return static_cast<std::uint32_t>(q3d::scene_vertex_bytes(1, shading_of(m), scene_features));
}

// Per vertex, the largest entry this program can need.
[[nodiscard]] constexpr std::uint32_t pool_vertex_bytes() {
#if defined(M0_BENCH_RUNTIME_FEATURES)
    return static_cast<std::uint32_t>(q3d::scene_vertex_bytes(1));
#else
    std::uint32_t b = 0;
    for (int m = 0; m < mode_count; ++m)
        if (linked(mode(m)) && vertex_bytes(mode(m)) > b) b = vertex_bytes(mode(m));
    return b;
#endif
}

// The scene's features, fixed (one kernel a mode) or picked per draw from the lighting.
#if defined(M0_BENCH_RUNTIME_FEATURES)
inline constexpr unsigned draw_features = q3d::features_of_lighting;
#else
inline constexpr unsigned draw_features = scene_features;
#endif

// One draw of row r through the front door (q3d::draw<Mode, Features>, q3d/scene.hpp).
template <class Target, class Depth>
q3d::status draw(bench_scene& s, const row& r, Target& t, Depth* d) {
    using q3d::shading;
    s.segment_k = r.k;
    s.budget_q8 = r.budget_q8;
    if constexpr (linked(mode::flat))
        if (r.shading == mode::flat) return q3d::draw<shading::flat, draw_features>(s, t, d);
    if constexpr (linked(mode::gouraud))
        if (r.shading == mode::gouraud) return q3d::draw<shading::gouraud, draw_features>(s, t, d);
    if constexpr (linked(mode::phong))
        if (r.shading == mode::phong) return q3d::draw<shading::phong, draw_features>(s, t, d);
    if constexpr (linked(mode::combined))
        if (r.shading == mode::combined) return q3d::draw<shading::combined, draw_features>(s, t, d);
    if constexpr (linked(mode::adaptive))
        if (r.shading == mode::adaptive) return q3d::draw<shading::adaptive, draw_features>(s, t, d);
    if constexpr (linked(mode::rows_combined))
        if (r.shading == mode::rows_combined) return q3d::draw<shading::rows_combined, draw_features>(s, t, d);
    return q3d::status::bad_argument;
}

} // namespace m0bench
