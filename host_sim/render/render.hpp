// host_sim/render/render.hpp - render a scene on the host through the same lib/ code firmware uses.
// Owned by the shading work; q3d-sim render / animate / tradeoff / the demo all call it.
#pragma once
#include <cstdint>
#include <string>

#include "image/image.hpp"
#include "render/framing.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

enum class shading_mode { flat, gouraud, phong, combined, adaptive, rows_combined };
// The modes' names on the command line and in csv files, in the enum's order.
inline constexpr const char* shading_mode_names[] = {"flat", "gouraud", "phong", "combined", "adaptive", "rows_combined"};
inline constexpr int shading_mode_count = 6;
enum class pixel_format { rgb565, rgb888, gray8, rgb666 };
enum class view_mode { shaded, overdraw, depth, normals };

struct render_options {
    shading_mode shading = shading_mode::adaptive;
    int k = 3;                  // combined: segments of 2^k pixels
    double budget_lsb = 1.0;    // adaptive: error budget in LSB of an 8-bit channel
    int width = 240, height = 240;
    pixel_format format = pixel_format::rgb888;
    int band_lines = 0;         // 0: full frame; else render in bands of this many lines
    bool cull_back = true;
    bool two_sided = false;     // light the back of a face like its front (open meshes, no culling)
    view_mode view = view_mode::shaded;
    std::uint32_t seed = 1;
    bool reference = false;     // the double-precision reference instead of lib/
    std::uint16_t turn = 0;     // model rotation about the turn axis, binary angle (2^16 = a turn)
    int turn_axis = 1;          // 0, 1, 2: the model turns about x, y, z
    camera_params camera;       // camera.framed: the orbit camera of framing.hpp, else the scenes' fixed one
    int shininess = 32;
    bool point_light = true;    // one directional light plus (when true) one point light
    bool local_viewer = false;  // a viewer at the eye (V per point) instead of at infinity
    int fill_lights = 0;        // 0..max_fill_lights more directional lights (scene_setup.hpp)
};

// Render `mesh` with the scene setup (camera fitted to the unit-size mesh, lights, material) into `out`
// (RGB888 whatever the format: RGB565, RGB666 and gray8 are expanded exactly; overdraw/depth views are gray in
// all three channels). False + err on a bad option or a library status.
bool render(const host_mesh& mesh, const render_options& opt, image_rgb& out, std::string& err);

// The overdraw view as a gray image: the exact count of fragments written per pixel (fragments that
// pass the depth test and are stored), saturated at 255.
bool render_overdraw(const host_mesh& mesh, const render_options& opt, image_gray& out, std::string& err);

// Views (render/views.hpp): overdraw and depth are gray in all three channels; normals maps the
// interpolated, normalised view-space normal n to round((n + 1) * 127.5) per channel.
// Shaded frames are drawn with a 16-bit depth buffer (nearer wins, strictly) and a vertex cache;
// k is 0..8 (q3d::shade::max_segment_k), the budget 0..255 LSB (adaptive uses k <= 6).

} // namespace q3d::sim
