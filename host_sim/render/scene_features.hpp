// host_sim/render/scene_features.hpp - the kernel's feature set for a scene, chosen once per draw:
// shade::with_features (the lighting-model bits) plus the two-sided bit, which with_features leaves
// to its callers (q3d/shade/light.hpp, feature_two_sided).
//
// Two-sided kernels are instantiated only for a viewer at infinity (features 0..3: specular and point
// lights either way), which is every scene the viewer builds: instantiating all eight would double the
// kernels draw_mode_<mode>.cpp compile (about 2.5 times their compile time under the sanitizers). A
// two-sided scene with a local viewer gets the kernel without the bit, which draw_checks.hpp refuses
// with status::unsupported: an error, never a one-sided image.
#pragma once
#include <type_traits>

#include "q3d/shade/light.hpp"
#include "q3d/shade/select.hpp"

namespace q3d::sim {

template <class Fn>
decltype(auto) with_scene_features(unsigned features, Fn&& fn) {
    using std::integral_constant;
    constexpr unsigned two = shade::feature_two_sided;
    if ((features & two) != 0) {
        switch (features & shade::all_features) {
        case 0: return fn(integral_constant<unsigned, 0 | two>{});
        case 1: return fn(integral_constant<unsigned, 1 | two>{});
        case 2: return fn(integral_constant<unsigned, 2 | two>{});
        case 3: return fn(integral_constant<unsigned, 3 | two>{});
        default: break;
        }
    }
    return shade::with_features(features, fn);
}

} // namespace q3d::sim
