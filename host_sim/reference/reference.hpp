// host_sim/reference/reference.hpp - the double-precision yardstick.
//
// The same scene as lib/ (render/scene_setup.hpp), the same coverage (lib/'s own pipeline and
// rasterizer produce the spans, and the same depth test decides visibility), the same formula
// (q3d/shade/light.hpp: Blinn-Phong, specular gated by clamp(16 N.L, 0, 1), saturation at 255): only the
// shading differs. At every pixel the interpolated normal (span value v + i * dv, read as a real
// number) and position are used in double: normalised exactly (a zero normal is +z, as in lib/),
// L, V, H exact, t^n by std::pow, colours Md * C / 255 exact; the sum is clamped to [0, 255] and
// rounded to nearest into RGB888.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "q3d/shade/light.hpp"
#include "render/scene_setup.hpp"

namespace q3d::sim {

struct ref_light {
    bool point = false;
    std::array<double, 3> v{};      // directional: unit vector to the light; point: position (view units)
    std::array<double, 3> kd{}, ks{};  // Md * C / 255 and Ms * C / 255, in LSB
};

struct ref_lighting {
    std::array<double, 3> ambient{};  // Ma * A / 255, LSB
    std::vector<ref_light> lights;
    int shininess = 1;
    bool local_viewer = false;
    bool two_sided = false;  // N.V < 0: N negated (feature_two_sided)
};

ref_lighting make_ref_lighting(const shade::light_set<scene_max_lights>& ls, const shade::material& m);

// The formula at one point: n any non-zero vector (zero: +z), p the view-space position in units.
// Returns unclamped channel intensities in LSB.
std::array<double, 3> ref_light_at(const ref_lighting& rl, std::array<double, 3> n, std::array<double, 3> p);

// Render the scene's reference into out (cleared to black first, sized from the scene). False + err
// on a library status.
bool render_reference(const scene_setup& s, image_rgb& out, std::string& err);

} // namespace q3d::sim
