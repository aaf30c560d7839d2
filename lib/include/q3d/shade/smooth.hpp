// q3d/shade/smooth.hpp - exact per-pixel lighting (phong_shader) and what the segment kernels share.
//
// phong_shader evaluates light_at at every pixel from the interpolated normal (and position), with the
// normal normalised by normalize_n: the most accurate and the most expensive mode. The varyings walk
// along the span by modular 32-bit additions of span::dv, which reproduces the rasterizer's value
// v + i * dv exactly (no drift of its own; tests/shade proves it on the longest span).
// Per pixel: 32-bit only (normalize_n, dot products, a table lookup per specular light).
#pragma once
#include <cstdint>

#include "q3d/shade/evaluate.hpp"
#include "q3d/shade/intensity.hpp"
#include "q3d/shade/vertex.hpp"
#include "q3d/shade/writer.hpp"

namespace q3d::shade {

// The lighting at the point whose varyings are vv[0..NV) (span units: value << 16, modular).
template <unsigned Features, int MaxLights, int NV>
[[nodiscard]] Q3D_SHADE_HOT rgb_intensity light_varyings(const lighting<MaxLights>& lt, const specular_table& spec,
                                                  const std::uint32_t* vv) {
    const vec3_n n = detail::unit_of(static_cast<std::int32_t>(vv[0]), static_cast<std::int32_t>(vv[1]),
                                     static_cast<std::int32_t>(vv[2]));
    std::int32_t p[3] = {0, 0, 0};
    if constexpr (needs_position(Features)) {
        static_assert(NV >= 6, "point lights and a local viewer need the position varyings");
        for (int c = 0; c < 3; ++c) p[c] = static_cast<std::int32_t>(vv[3 + c]) >> 8;  // 2^-(F+8) units
    }
    return light_at<Features>(lt, spec, n, p);
}

template <int NV>
constexpr void load_varyings(const span<NV>& s, std::uint32_t* v, std::uint32_t* dv) {
    for (int i = 0; i < NV; ++i) {
        v[i] = static_cast<std::uint32_t>(s.v[i]);
        dv[i] = static_cast<std::uint32_t>(s.dv[i]);
    }
}

template <class Target, class Depth, unsigned Features, int MaxLights = default_max_lights>
class phong_shader {
    static_assert(is_target_v<Target>, "phong_shader needs a target (target.hpp)");

public:
    using pixel_type = typename Target::pixel_type;
    static constexpr bool uses_depth = has_depth<Depth>;  // no depth plane without a depth buffer
    constexpr phong_shader(Target& t, Depth* d, const lighting<MaxLights>& lt, const specular_table& spec)
        : target_(&t), depth_(d), lt_(&lt), spec_(&spec) {}

    template <int NV>
    void operator()(const span<NV>& s) const {
        depth_cursor<Depth> z(depth_, s);
        run_writer<Target> out(*target_, s.y);
        std::uint32_t v[NV], dv[NV];
        load_varyings(s, v, dv);
        for (int x = s.x0; x < s.x1; ++x) {
            if (z.pass(x)) out.put(x, pack<pixel_type>(light_varyings<Features, MaxLights, NV>(*lt_, *spec_, v)));
            for (int i = 0; i < NV; ++i) v[i] += dv[i];
        }
    }

private:
    Target* target_;
    Depth* depth_;
    const lighting<MaxLights>* lt_;
    const specular_table* spec_;
};

} // namespace q3d::shade
