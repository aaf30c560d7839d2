// q3d/shade/draw_checks.hpp - what every shade::draw_* checks before it touches a pixel.
//
// status.hpp promises that bad input never makes the library write out of bounds. The draw calls get
// the target, the depth buffer and a draw_config from the caller, so they check here, once per draw:
//   clip      the clip a draw uses is cfg.raster.clip intersected with target.bounds(): a band buffer
//             drawn with the whole frame's clip draws the band's rows only. An unset clip (rect{}, all
//             zeros) means the whole target.
//   buffers   a framebuffer or depth buffer whose validate() fails (null, sizes not positive), and a
//             null depth pointer where the kernel is compiled with depth_buffer: bad_argument. A depth
//             buffer that does not cover every pixel the draw may write (the clip above within the
//             viewport): buffer_too_small, since a draw clipped to it would leave the rest of the
//             target unshaded and say ok.
//   mesh      null positions with vertices: bad_argument (the indices are validate_indices', pipeline.hpp).
//   features  the kernel's Features must hold every bit the lighting needs (lighting::features, from
//             prepare()); a missing one would give wrong light: status::unsupported. (A Spec of
//             no_specular with feature_specular is a compile-time error, evaluate.hpp.)
//   units     the shade_transform's position_frac_bits is the one source; the lighting's copy (its
//             point-light positions were converted with it) must agree: else bad_argument. Light
//             counts outside 0..MaxLights and, with feature_specular, a t^n table that was never
//             built are bad_argument too.
// Cost: a few compares per draw.
// checked_draw is the preamble of every shade::draw_* (draw.hpp): the checks, then the kernel with
// the checked config.
#pragma once
#include <type_traits>
#include <utility>

#include "q3d/depth.hpp"
#include "q3d/geometry/pipeline.hpp"
#include "q3d/shade/specular.hpp"
#include "q3d/shade/vertex.hpp"
#include "q3d/status.hpp"
#include "q3d/target.hpp"

namespace q3d::shade {

namespace detail {
template <class T, class = void>
struct has_validate : std::false_type {};
template <class T>
struct has_validate<T, std::void_t<decltype(std::declval<const T&>().validate())>> : std::true_type {};

template <class T>
[[nodiscard]] constexpr bool valid_view(const T& t) {
    if constexpr (has_validate<T>::value) return t.validate() == status::ok;
    else return true;
}
} // namespace detail

// The clip rectangle a draw into `target` may cover (see the top of the file).
template <class Target>
[[nodiscard]] constexpr rect target_clip(rect clip, const Target& target) {
    return clip == rect{} ? target.bounds() : intersect(clip, target.bounds());
}

// The rectangle of pixels a draw with clip `clip` (already within the target) may write: within the
// viewport too. The pipeline rejects a non-positive viewport, so an empty one is returned as is.
[[nodiscard]] constexpr rect drawn_rect(rect clip, const draw_config& cfg) {
    if (cfg.width <= 0 || cfg.height <= 0) return clip;
    return intersect(clip, rect{cfg.viewport_x, cfg.viewport_y, cfg.viewport_x + cfg.width, cfg.viewport_y + cfg.height});
}

// Checks the draw's inputs and fills `out` with cfg and its safe clip; out untouched on failure.
template <unsigned Features, class Target, class Depth, int MaxLights, class Spec>
[[nodiscard]] constexpr status check_draw(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                          const lighting<MaxLights>& lt, const Spec& spec, const Target& target,
                                          const Depth* depth, draw_config& out) {
    static_assert(is_target_v<Target>, "the target must satisfy q3d/target.hpp's contract");
    if ((lt.features & ~Features) != 0) return status::unsupported;
    if (m.positions == nullptr && m.vertex_count > 0) return status::bad_argument;
    if (st.position_frac_bits != lt.position_frac_bits) return status::bad_argument;
    if (lt.dir_count < 0 || lt.dir_count > MaxLights || lt.point_count < 0 || lt.point_count > MaxLights)
        return status::bad_argument;
    if constexpr ((Features & feature_specular) != 0 && std::is_same_v<Spec, specular_table>) {
        if (spec.entries() == nullptr || spec.bits() < min_specular_bits || spec.bits() > max_specular_bits)
            return status::bad_argument;
    } else {
        (void)spec;
    }
    if (!detail::valid_view(target)) return status::bad_argument;
    const rect clip = target_clip(cfg.raster.clip, target);
    if constexpr (!std::is_same_v<Depth, no_depth>) {
        if (depth == nullptr || !detail::valid_view(*depth)) return status::bad_argument;
        const rect drawn = drawn_rect(clip, cfg);
        if (!drawn.empty() && intersect(drawn, depth->bounds()) != drawn) return status::buffer_too_small;
    } else {
        (void)depth;
    }
    out = cfg;
    out.raster.clip = clip;
    return status::ok;
}

// The preamble of every draw_*: check_draw, then kernel(const draw_config& checked) -> status.
template <unsigned Features, class Target, class Depth, int MaxLights, class Spec, class KernelFn>
[[nodiscard]] status checked_draw(const mesh& m, const shade_transform& st, const draw_config& cfg,
                                  const lighting<MaxLights>& lt, const Spec& spec, const Target& target,
                                  const Depth* depth, KernelFn&& kernel) {
    draw_config c{};
    const status s = check_draw<Features>(m, st, cfg, lt, spec, target, depth, c);
    return s == status::ok ? kernel(static_cast<const draw_config&>(c)) : s;
}

} // namespace q3d::shade
