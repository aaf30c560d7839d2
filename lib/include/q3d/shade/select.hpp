// q3d/shade/select.hpp - picking the kernel once per draw from what the scene needs.
//
//   status s = shade::with_features(lighting.features, [&](auto f) {
//       return shade::draw_combined<decltype(f)::value>(mesh, st, cfg, lighting, spec, fb, depth, 3);
//   });
//
// with_features calls fn with std::integral_constant<unsigned, F> for F = features & all_features, so
// the kernel that runs contains only the work the scene needs (no specular: no pow; directional
// lights and a viewer at infinity: constant L and H, no position varyings), chosen by one switch per
// draw, never per pixel. It instantiates fn for all 8 feature sets: firmware whose scene is fixed
// names the features at compile time instead and links one kernel.
#pragma once
#include <type_traits>

#include "q3d/shade/light.hpp"

namespace q3d::shade {

template <class Fn>
decltype(auto) with_features(unsigned features, Fn&& fn) {
    using std::integral_constant;
    switch (features & all_features) {
    case 0: return fn(integral_constant<unsigned, 0>{});
    case 1: return fn(integral_constant<unsigned, 1>{});
    case 2: return fn(integral_constant<unsigned, 2>{});
    case 3: return fn(integral_constant<unsigned, 3>{});
    case 4: return fn(integral_constant<unsigned, 4>{});
    case 5: return fn(integral_constant<unsigned, 5>{});
    case 6: return fn(integral_constant<unsigned, 6>{});
    default: return fn(integral_constant<unsigned, 7>{});
    }
}

} // namespace q3d::shade
