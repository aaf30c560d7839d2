// q3d/shade/draw.hpp - one call per shading mode: the mesh through geometry's draw_indexed with the
// mode's vertex hook, triangle hook and span kernel.
//
//   status s = shade::draw_combined<Features>(mesh, st, cfg, lighting, spec, target, depth, k, cache);
//
// Features are the feature_* bits (light.hpp) the kernel is compiled for; use lighting.features, at
// compile time when the scene is fixed, or through with_features() (select.hpp) once per draw. A
// feature bit set that the lighting does not need only costs time; one missing is status::unsupported.
// Every draw first runs check_draw (draw_checks.hpp, through checked_draw): its clip is cfg.raster.clip
// (rect{}: the whole target) intersected with the target's bounds, so no draw writes outside them.
// depth: nullptr with Depth = no_depth, else a depth_buffer covering every pixel the draw may write
// (else status::buffer_too_small).
// cache: optional, NV as the mode needs (flat 0, gouraud 3, smooth modes smooth_varyings<Features>, 3 or 6):
//   clip_vertex<NV>[mesh.vertex_count] (a vertex cache), frame_vertex<NV>[mesh.vertex_count] (geometry
//   once per vertex: outcodes and projections too) or a band_frame<NV> (banded frames, band_frame.hpp);
//   see pipeline.hpp. Omit it (or pass a typed null pointer) for no cache.
// spec: the specular_table, or no_specular{} for flat and gouraud without feature_specular.
// Each function exists separately, so firmware that calls draw_gouraud alone links no Phong code:
//   shade::draw_gouraud<0>(mesh, st, cfg, lighting, shade::no_specular{}, fb, (no_depth*)nullptr)
// (tests/firmware/check_objects.sh greps the linked program's symbols for it).
#pragma once
#include <cstdint>

#include "q3d/geometry/pipeline.hpp"
#include "q3d/shade/adaptive_shader.hpp"
#include "q3d/shade/combined.hpp"
#include "q3d/shade/draw_checks.hpp"
#include "q3d/shade/flat.hpp"
#include "q3d/shade/gouraud.hpp"
#include "q3d/shade/smooth.hpp"
#include "q3d/shade/vertex.hpp"

namespace q3d::shade {

template <unsigned Features, class Target, class Depth, int MaxLights, class Spec, class Vertices = clip_vertex<0>>
[[nodiscard]] status draw_flat(const mesh& m, const shade_transform& st, const draw_config& cfg,
                               const lighting<MaxLights>& lt, const Spec& spec, Target& target, Depth* depth,
                               Vertices* cache = nullptr) {
    return checked_draw<Features>(m, st, cfg, lt, spec, target, depth, [&](const draw_config& c) {
        flat_shader<Target, Depth> shader(target, depth);
        flat_triangle<Features, MaxLights, Target, Depth, Spec> tri{&m, &st, &lt, &spec, &shader,
                                                                    rows_are_small(st.xf.model_view, 3)};
        return draw_indexed<0>(m, c, position_vertex{&m, &st, rows_are_small(st.xf.mvp)}, tri, shader, cache);
    });
}

template <unsigned Features, class Target, class Depth, int MaxLights, class Spec,
          class Vertices = clip_vertex<gouraud_varyings>>
[[nodiscard]] status draw_gouraud(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                  const lighting<MaxLights>& lt, const Spec& spec, Target& target, Depth* depth,
                                  Vertices* cache = nullptr) {
    return checked_draw<Features>(m, st, cfg, lt, spec, target, depth, [&](const draw_config& c) {
        gouraud_shader<Target, Depth> shader(target, depth);
        gouraud_vertex<Features, MaxLights, Spec> vertex{&m, &st, &lt, &spec, rows_are_small(st.xf.mvp)};
        return draw_indexed<gouraud_varyings>(m, c, vertex, accept_all{}, shader, cache);
    });
}

template <unsigned Features, class Target, class Depth, int MaxLights,
          class Vertices = clip_vertex<smooth_varyings<Features>>>
[[nodiscard]] status draw_phong(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                const lighting<MaxLights>& lt, const specular_table& spec, Target& target,
                                Depth* depth, Vertices* cache = nullptr) {
    return checked_draw<Features>(m, st, cfg, lt, spec, target, depth, [&](const draw_config& c) {
        phong_shader<Target, Depth, Features, MaxLights> shader(target, depth, lt, spec);
        smooth_vertex<Features> vertex{&m, &st, rows_are_small(st.xf.mvp)};
        return draw_indexed<smooth_varyings<Features>>(m, c, vertex, accept_all{}, shader, cache);
    });
}

template <unsigned Features, partial_segment Partial = partial_segment::reciprocal, class Target, class Depth,
          int MaxLights, class Vertices = clip_vertex<smooth_varyings<Features>>>
[[nodiscard]] status draw_combined(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                   const lighting<MaxLights>& lt, const specular_table& spec, Target& target,
                                   Depth* depth, int k, Vertices* cache = nullptr) {
    return checked_draw<Features>(m, st, cfg, lt, spec, target, depth, [&](const draw_config& c) {
        combined_shader<Target, Depth, Features, MaxLights, Partial> shader(target, depth, lt, spec, k);
        smooth_vertex<Features> vertex{&m, &st, rows_are_small(st.xf.mvp)};
        return draw_indexed<smooth_varyings<Features>>(m, c, vertex, accept_all{}, shader, cache);
    });
}

// budget_q8: the error budget in LSB << 8 (256 = 1 LSB); k_max: the longest segments allowed.
// cache: adaptive_varyings<Features> (6) varyings a vertex (normal + vertex lighting or position), in any of
//   the cache forms above (clip_vertex, frame_vertex, band_frame).
// draw_adaptive_tuned: the same with the size thresholds below which a triangle skips a decision
//   (adaptive_tuning, adaptive_shader.hpp; speed only: draw_adaptive takes the defaults, measured on
//   the standard scenes).
template <unsigned Features, class Target, class Depth, int MaxLights,
          class Vertices = clip_vertex<adaptive_varyings<Features>>>
[[nodiscard]] status draw_adaptive_tuned(const adaptive_tuning& tuning, const mesh& m, const shade_transform& st,
                                         const draw_config& cfg, const lighting<MaxLights>& lt,
                                         const specular_table& spec, Target& target, Depth* depth,
                                         std::uint32_t budget_q8, int k_max = 6, Vertices* cache = nullptr) {
    return checked_draw<Features>(m, st, cfg, lt, spec, target, depth, [&](const draw_config& c) {
        adaptive_shader<Target, Depth, Features, MaxLights> shader(target, depth, lt, spec, budget_q8, k_max);
        shader.set_tuning(tuning);
        shader.set_sub_bits(c.raster.sub_bits);
        adaptive_vertex<Features, MaxLights> vertex{&m, &st, &lt, &spec, rows_are_small(st.xf.mvp)};
        return draw_indexed<adaptive_varyings<Features>>(m, c, vertex, shader.triangle_hook(), shader, cache);
    });
}
template <unsigned Features, class Target, class Depth, int MaxLights,
          class Vertices = clip_vertex<adaptive_varyings<Features>>>
[[nodiscard]] status draw_adaptive(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                   const lighting<MaxLights>& lt, const specular_table& spec, Target& target,
                                   Depth* depth, std::uint32_t budget_q8, int k_max = 6,
                                   Vertices* cache = nullptr) {
    return draw_adaptive_tuned<Features>(adaptive_tuning{}, m, st, cfg, lt, spec, target, depth, budget_q8, k_max, cache);
}

} // namespace q3d::shade
