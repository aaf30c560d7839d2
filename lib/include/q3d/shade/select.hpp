// q3d/shade/select.hpp - picking the kernel once per draw from what the scene needs.
//
//   status s = shade::with_features(lighting.features, [&](auto f) {
//       return shade::draw_combined<decltype(f)::value>(mesh, st, cfg, lighting, spec, fb, depth, 3);
//   });
//
// with_features calls fn with std::integral_constant<unsigned, F> for F = features & kernel_features
// (every bit a scene's lighting can need: specular, point lights, a local viewer, two-sided), so the
// kernel that runs contains only the work the scene needs (no specular: no pow; directional lights
// and a viewer at infinity: constant L and H, no position varyings), chosen by one switch per draw,
// never per pixel. It instantiates fn for all 16 feature sets: firmware whose scene is fixed names
// the features at compile time instead and links one kernel (q3d::draw<Mode, Features>, scene.hpp).
#pragma once
#include <type_traits>
#include <utility>

#include "q3d/shade/light.hpp"

namespace q3d::shade {

// Every feature bit a scene's lighting sets (lighting::features) and a kernel is compiled for.
inline constexpr unsigned kernel_features = all_features | feature_two_sided;

namespace detail {
// One entry per feature set, indexed by the bits (a table in flash, one indirect call per draw).
template <class Fn, unsigned... F>
decltype(auto) with_feature_set(unsigned features, Fn& fn, std::integer_sequence<unsigned, F...>) {
    using R = decltype(fn(std::integral_constant<unsigned, 0>{}));
    static constexpr R (*const kernels[])(Fn&) = {[](Fn& f) -> R { return f(std::integral_constant<unsigned, F>{}); }...};
    return kernels[features & kernel_features](fn);
}
} // namespace detail

template <class Fn>
decltype(auto) with_features(unsigned features, Fn&& fn) {
    return detail::with_feature_set(features, fn, std::make_integer_sequence<unsigned, kernel_features + 1>{});
}

} // namespace q3d::shade
