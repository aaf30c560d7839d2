// q3d/shade/light.hpp - what a scene tells the shaders: lights, a material, a viewer.
//
// Conventions of all of q3d/shade (stated once here):
//   - Everything is in view space: the camera sits at the origin looking down -z, +y up, so the
//     direction towards an infinitely distant viewer is +z.
//   - Colours are 8-bit per channel (rgb8); 255 means 1.0. A channel's light intensity is
//       I = Ma*A + sum over lights of  Md*C * max(0, N.L)  +  Ms*C * g(N.L) * max(0, N.H)^n   [Blinn-Phong]
//     with M* the material colours, A the ambient light, C a light's colour, N the unit surface
//     normal, L the unit vector towards the light, H = normalize(L + V) the half vector, V the unit
//     vector towards the viewer and n the shininess. No attenuation. The sum saturates at 255.
//     g = clamp(16 N.L, 0, 1) is the specular gate: no highlight on the unlit side, opened over
//     0 < N.L < 1/16 rather than at N.L = 0 at once (a step there would turn a rounding of N.L into
//     a jump of up to 64 LSB at low shininess; shade/evaluate.hpp gated_specular).
//   - Blinn's N.H, not Phong's R.V: with directional lights and a viewer at infinity H is constant per
//     light for a whole draw, so a pixel needs only dot products (R depends on N and would need a
//     reflection per pixel and light). The double reference (host_sim/reference) uses the same formula.
//   - Inside kernels a channel intensity is an unsigned 8.16 value in a uint32 (LSB of an 8-bit
//     channel with 16 fraction bits), saturated to [0, 255 << 16]; it is rounded to nearest only when
//     packed into a pixel. Intensities never wrap.
#pragma once
#include <cstdint>

#include "q3d/pixel.hpp"
#include "q3d/vec.hpp"

namespace q3d::shade {

// Lights a light_set holds when the caller does not say (a compile-time maximum per instance).
inline constexpr int default_max_lights = 4;
// Shininess accepted by the kernels: 1 .. max_shininess (integer Blinn exponent).
inline constexpr int max_shininess = 1024;

enum class light_kind : std::uint8_t { directional, point };
enum class viewer_kind : std::uint8_t { infinite, local };

struct light {
    light_kind kind = light_kind::directional;
    // directional: the direction towards the light (any non-zero length, normalised in setup);
    // point: the light's position. View space, object units, q16_16.
    vec3_16 vector{q16_16::from_int(0), q16_16::from_int(0), q16_16::from_int(1)};
    rgb8 color{255, 255, 255};
};

struct material {
    rgb8 ambient{26, 26, 26};
    rgb8 diffuse{180, 180, 180};
    rgb8 specular{128, 128, 128};
    int shininess = 32;  // 1 .. max_shininess
};

template <int MaxLights = default_max_lights>
struct light_set {
    static_assert(MaxLights >= 1 && MaxLights <= 16, "1..16 lights");
    static constexpr int capacity = MaxLights;
    light lights[MaxLights]{};
    int count = 0;
    rgb8 ambient{255, 255, 255};  // ambient light colour (scaled by material.ambient)
    viewer_kind viewer = viewer_kind::infinite;
    bool two_sided = false;  // light a face seen from its back as its front (feature_two_sided)

    // Appends a light; false (and nothing changes) when the set is full.
    constexpr bool add(const light& l) {
        if (count >= MaxLights) return false;
        lights[count++] = l;
        return true;
    }
};

// What a draw needs beyond the cheapest kernel, as bits of a template argument `unsigned Features`:
// chosen once per draw (select.hpp), so a kernel contains only the work its scene requires.
inline constexpr unsigned feature_specular = 1u;      // a non-zero specular product: evaluate t^n
inline constexpr unsigned feature_point_lights = 2u;  // point lights: L (and H) per evaluated point
inline constexpr unsigned feature_local_viewer = 4u;  // a local viewer: V (and H) per evaluated point
inline constexpr unsigned all_features = 7u;
// Two-sided lighting (for open meshes drawn without culling): where the normal points away from the
// viewer (N.V < 0) it is negated before lighting, so the back of a surface is lit like its front. Not
// in all_features (the lighting-model bits); with_features dispatches it too (kernel_features,
// select.hpp).
// Off, it costs nothing; on, one dot product and a select per evaluated point.
inline constexpr unsigned feature_two_sided = 8u;
// Not a scene's feature: the adaptive kernel adds it to F for its triangles that every directional
// light lights all over, whose exact evaluations then take the diffuse sum as one 3x3 product
// (linear_diffuse.hpp).
inline constexpr unsigned feature_linear_diffuse = 16u;

// The specular gate's ramp: g = clamp(N.L / 2^-4, 0, 1), its end in the formats that use it.
inline constexpr std::uint32_t specular_ramp_shift = 11;                       // 1/16 = 2^11 in 1.15
inline constexpr std::uint32_t specular_ramp_d15 = 1u << specular_ramp_shift;  // N.L = 1/16 in 1.15
inline constexpr std::int32_t specular_ramp_q14 = 1 << 10;                     // N.L = 1/16 in q14 units

// Whether kernels of these features need the view-space position as a varying.
[[nodiscard]] constexpr bool needs_position(unsigned features) {
    return (features & (feature_point_lights | feature_local_viewer)) != 0;
}

} // namespace q3d::shade
