// q3d/shade/smooth.hpp - exact per-pixel lighting (phong_shader) and what the segment kernels share.
//
// phong_shader evaluates light_at at every pixel from the interpolated normal (and position), with the
// normal normalised by normalize_n: the most accurate and the most expensive mode. The varyings walk
// along the span by modular 32-bit additions of span::dv, which reproduces the rasterizer's value
// v + i * dv exactly (no drift of its own; tests/shade proves it on the longest span).
// Per pixel: 32-bit only (normalize_n, dot products, a table lookup per specular light).
#pragma once
#include <cstdint>
#include <type_traits>

#include "q3d/shade/evaluate.hpp"
#include "q3d/shade/intensity.hpp"
#include "q3d/shade/linear_diffuse.hpp"
#include "q3d/shade/vertex.hpp"
#include "q3d/shade/writer.hpp"

namespace q3d::shade {

// The unit normal of the interpolated normal varyings (span units: value << 16, modular).
[[nodiscard]] Q3D_SHADE_HOT q3d::detail::unit_i32 normal_of_varyings(const std::uint32_t* vv) {
    return detail::unit_of_i32(static_cast<std::int32_t>(vv[0]), static_cast<std::int32_t>(vv[1]),
                               static_cast<std::int32_t>(vv[2]));
}

// The lighting at the point whose varyings are vv[0..NV) (span units: value << 16, modular).
template <unsigned Features, int MaxLights, int NV>
[[nodiscard]] Q3D_SHADE_HOT rgb_intensity light_varyings(const lighting<MaxLights>& lt, const specular_table& spec,
                                                  const std::uint32_t* vv) {
    const vec3_n n = q3d::detail::to_vec3_n(normal_of_varyings(vv));
    std::int32_t p[3] = {0, 0, 0};
    if constexpr (needs_position(Features)) {
        static_assert(NV >= 6, "point lights and a local viewer need the position varyings");
        for (int c = 0; c < 3; ++c) p[c] = static_cast<std::int32_t>(vv[3 + c]) >> 8;  // 2^-(F+8) units
    }
    return light_at<Features>(lt, spec, n, p);
}

// What a kernel's exact evaluation reads, prepared once per draw in its constructor: pixel_lighting
// for directional lights with a viewer at infinity (the fast path: light_sum_px, the same values as
// light_varyings), else the lighting and table themselves. Bias: see pixel_lighting. The fast path
// copies the lighting when the kernel is constructed (draw.hpp does so per draw): a kernel object
// kept across a change of its lighting must be constructed again.
// Only the state its path reads: the pixel_lighting copy on the fast path, the two pointers otherwise.
// With feature_linear_diffuse the fast path's diffuse sum is the 3x3 product (linear_diffuse.hpp):
// within linear_diffuse_error_q8 of light_varyings, for normals where every light is lit.
template <unsigned Features, int MaxLights>
class exact_light {
    static constexpr bool fast = !needs_position(Features);
    static constexpr bool linear = fast && (Features & feature_linear_diffuse) != 0;
    struct source {
        const lighting<MaxLights>* lt;
        const specular_table* spec;
    };
    using state = std::conditional_t<linear, linear_lighting<MaxLights>,
                                     std::conditional_t<fast, pixel_lighting<MaxLights>, source>>;
    static constexpr state state_of(const lighting<MaxLights>& lt, const specular_table& spec, std::uint32_t bias) {
        if constexpr (linear) return linear_lighting_of(lt, spec, bias);
        else if constexpr (fast) return pixel_lighting_of(lt, spec, bias);
        else return source{&lt, &spec};
    }

public:
    constexpr exact_light(const lighting<MaxLights>& lt, const specular_table& spec, std::uint32_t bias)
        : s_(state_of(lt, spec, bias)) {}
    // The unsaturated sum start + terms (start = ambient + bias) at varyings vv.
    template <int NV>
    [[nodiscard]] Q3D_SHADE_HOT rgb_intensity sum(const std::uint32_t* vv) const {
        if constexpr (linear) return light_sum_linear<Features>(s_, normal_of_varyings(vv));
        else if constexpr (fast) return light_sum_px<Features>(s_, normal_of_varyings(vv));
        else return at<NV>(vv);  // light_varyings' saturated value: bias 0 only (combined_shader)
    }
    // light_varyings' value: the sum saturated (bias 0).
    template <int NV>
    [[nodiscard]] Q3D_SHADE_HOT rgb_intensity at(const std::uint32_t* vv) const {
        if constexpr (fast) return saturated(sum<NV>(vv));
        else return light_varyings<Features, MaxLights, NV>(*s_.lt, *s_.spec, vv);
    }

private:
    state s_;
};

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
        : target_(&t), depth_(d), light_(lt, spec, fast ? channel_round : 0u) {}
    // Another lighting for the spans that follow, prepared as the constructor prepares its own (the
    // adaptive kernel's frozen triangles: adaptive_freeze.hpp).
    constexpr void set_lighting(const lighting<MaxLights>& lt, const specular_table& spec) {
        light_ = exact_light<Features, MaxLights>(lt, spec, fast ? channel_round : 0u);
    }

    template <int NV>
    void operator()(const span<NV>& s) const {
        depth_cursor<Depth> z(depth_, s);
        run_writer<Target> out(*target_, s.y);
        std::uint32_t v[NV];
        for (int i = 0; i < NV; ++i) v[i] = static_cast<std::uint32_t>(s.v[i]);
        for (int x = s.x0; x < s.x1; ++x) {
            if (z.pass(x)) out.put(x, pixel<NV>(v));
            for (int i = 0; i < NV; ++i) v[i] += static_cast<std::uint32_t>(s.dv[i]);
        }
    }

private:
    static constexpr bool fast = !needs_position(Features);
    // pack(saturated(sum)) computed as pack_biased(sum + 2^15): see intensity.hpp.
    template <int NV>
    [[nodiscard]] Q3D_SHADE_HOT pixel_type pixel(const std::uint32_t* v) const {
        if constexpr (fast) return pack_biased<pixel_type>(light_.template sum<NV>(v));
        else return pack<pixel_type>(light_.template at<NV>(v));
    }
    Target* target_;
    Depth* depth_;
    exact_light<Features, MaxLights> light_;
};

} // namespace q3d::shade
