// host_sim/render/scene_features.hpp - the kernel's feature set for a scene, chosen once per draw:
// shade::with_features (the lighting-model bits) plus the two-sided bit, which with_features leaves
// to its callers (q3d/shade/light.hpp, feature_two_sided).
#pragma once
#include <type_traits>

#include "q3d/shade/light.hpp"
#include "q3d/shade/select.hpp"

namespace q3d::sim {

template <class Fn>
decltype(auto) with_scene_features(unsigned features, Fn&& fn) {
    if ((features & shade::feature_two_sided) == 0) return shade::with_features(features, fn);
    return shade::with_features(features, [&](auto f) {
        return fn(std::integral_constant<unsigned, decltype(f)::value | shade::feature_two_sided>{});
    });
}

} // namespace q3d::sim
