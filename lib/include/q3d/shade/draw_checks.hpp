// q3d/shade/draw_checks.hpp - what every shade::draw_* checks before it touches a pixel.
//
// status.hpp promises that bad input never makes the library write out of bounds. The draw calls get
// the target, the depth buffer and a draw_config from the caller, so they check here, once per draw:
//   clip      the clip a draw uses is cfg.raster.clip intersected with target.bounds() and, with a
//             depth buffer, with its bounds: a band buffer drawn with the whole frame's clip draws the
//             band's rows only. An unset clip (rect{}, all zeros) means the whole target.
//   buffers   a framebuffer or depth buffer whose validate() fails (null, sizes not positive), and a
//             null depth pointer where the kernel is compiled with depth_buffer: bad_argument.
//   features  the kernel's Features must hold every bit the lighting needs (lighting::features, from
//             prepare()); a missing one would give wrong light: status::unsupported. (A Spec of
//             no_specular with feature_specular is a compile-time error, evaluate.hpp.)
//   units     the shade_transform's position_frac_bits is the one source; the lighting's copy (its
//             point-light positions were converted with it) must agree: else bad_argument. Light
//             counts outside 0..MaxLights and, with feature_specular, a t^n table that was never
//             built are bad_argument too.
// Cost: a few compares per draw.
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

// Checks the draw's inputs and fills `out` with cfg and its safe clip; out untouched on failure.
template <unsigned Features, class Target, class Depth, int MaxLights, class Spec>
[[nodiscard]] constexpr status check_draw(const shade_transform& st, const draw_config& cfg,
                                          const lighting<MaxLights>& lt, const Spec& spec, const Target& target,
                                          const Depth* depth, draw_config& out) {
    static_assert(is_target_v<Target>, "the target must satisfy q3d/target.hpp's contract");
    if ((lt.features & ~Features) != 0) return status::unsupported;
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
    rect clip = target_clip(cfg.raster.clip, target);
    if constexpr (!std::is_same_v<Depth, no_depth>) {
        if (depth == nullptr || !detail::valid_view(*depth)) return status::bad_argument;
        clip = intersect(clip, depth->bounds());
    } else {
        (void)depth;
    }
    out = cfg;
    out.raster.clip = clip;
    return status::ok;
}

} // namespace q3d::shade
