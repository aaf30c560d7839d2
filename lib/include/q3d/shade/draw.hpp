// q3d/shade/draw.hpp - one call per shading mode: the mesh through geometry's draw_indexed with the
// mode's vertex hook, triangle hook and span kernel.
//
//   status s = shade::draw_combined<Features>(mesh, st, cfg, lighting, spec, target, depth, k, cache);
//
// Features are the feature_* bits (light.hpp) the kernel is compiled for; use lighting.features, at
// compile time when the scene is fixed, or through with_features() (select.hpp) once per draw. A
// feature bit set that the lighting does not need only costs time; one missing gives wrong light
// (point lights ignored, the viewer taken at infinity), never undefined behaviour.
// depth: nullptr with Depth = no_depth, else a depth_buffer covering the target's rows.
// cache: optional, mesh.vertex_count entries of clip_vertex<NV> (pipeline.hpp), NV as the mode needs:
//   flat 0, gouraud 3, smooth modes smooth_varyings<Features> (3 or 6).
// spec: the specular_table, or no_specular{} for flat and gouraud without feature_specular.
// Each function exists separately, so firmware that calls draw_gouraud alone links no Phong code:
//   shade::draw_gouraud<0>(mesh, st, cfg, lighting, shade::no_specular{}, fb, (no_depth*)nullptr)
// (tests/firmware/check_objects.sh greps the linked program's symbols for it).
#pragma once
#include <cstdint>

#include "q3d/geometry/pipeline.hpp"
#include "q3d/shade/adaptive_shader.hpp"
#include "q3d/shade/combined.hpp"
#include "q3d/shade/flat.hpp"
#include "q3d/shade/gouraud.hpp"
#include "q3d/shade/smooth.hpp"
#include "q3d/shade/vertex.hpp"

namespace q3d::shade {

template <unsigned Features, class Target, class Depth, int MaxLights, class Spec>
[[nodiscard]] status draw_flat(const mesh& m, const shade_transform& st, const draw_config& cfg,
                               const lighting<MaxLights>& lt, const Spec& spec, Target& target, Depth* depth,
                               clip_vertex<0>* cache = nullptr) {
    flat_shader<Target, Depth> shader(target, depth);
    flat_triangle<Features, MaxLights, Target, Depth, Spec> tri{&m, &st, &lt, &spec, &shader};
    return draw_indexed<0>(m, cfg, position_vertex{&m, &st}, tri, shader, cache);
}

template <unsigned Features, class Target, class Depth, int MaxLights, class Spec>
[[nodiscard]] status draw_gouraud(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                  const lighting<MaxLights>& lt, const Spec& spec, Target& target, Depth* depth,
                                  clip_vertex<gouraud_varyings>* cache = nullptr) {
    gouraud_shader<Target, Depth> shader(target, depth);
    return draw_indexed<gouraud_varyings>(m, cfg, gouraud_vertex<Features, MaxLights, Spec>{&m, &st, &lt, &spec},
                                          accept_all{}, shader, cache);
}

template <unsigned Features, class Target, class Depth, int MaxLights>
[[nodiscard]] status draw_phong(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                const lighting<MaxLights>& lt, const specular_table& spec, Target& target,
                                Depth* depth, clip_vertex<smooth_varyings<Features>>* cache = nullptr) {
    phong_shader<Target, Depth, Features, MaxLights> shader(target, depth, lt, spec);
    return draw_indexed<smooth_varyings<Features>>(m, cfg, smooth_vertex<Features>{&m, &st}, accept_all{}, shader,
                                                   cache);
}

template <unsigned Features, partial_segment Partial = partial_segment::reciprocal, class Target, class Depth,
          int MaxLights>
[[nodiscard]] status draw_combined(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                   const lighting<MaxLights>& lt, const specular_table& spec, Target& target,
                                   Depth* depth, int k, clip_vertex<smooth_varyings<Features>>* cache = nullptr) {
    combined_shader<Target, Depth, Features, MaxLights, Partial> shader(target, depth, lt, spec, k);
    return draw_indexed<smooth_varyings<Features>>(m, cfg, smooth_vertex<Features>{&m, &st}, accept_all{}, shader,
                                                   cache);
}

// budget_q8: the error budget in LSB << 8 (256 = 1 LSB); k_max: the longest segments allowed.
// cache: adaptive_varyings<Features> (6) varyings a vertex (normal + vertex lighting or position).
template <unsigned Features, class Target, class Depth, int MaxLights>
[[nodiscard]] status draw_adaptive(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                   const lighting<MaxLights>& lt, const specular_table& spec, Target& target,
                                   Depth* depth, std::uint32_t budget_q8, int k_max = 6,
                                   clip_vertex<adaptive_varyings<Features>>* cache = nullptr) {
    adaptive_shader<Target, Depth, Features, MaxLights> shader(target, depth, lt, spec, budget_q8, k_max);
    return draw_indexed<adaptive_varyings<Features>>(m, cfg, adaptive_vertex<Features, MaxLights>{&m, &st, &lt, &spec},
                                                     shader.triangle_hook(), shader, cache);
}

} // namespace q3d::shade
