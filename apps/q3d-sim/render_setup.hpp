// apps/q3d-sim/render_setup.hpp - the render options shared by render, animate and the demo: register
// them on a parser, turn them into render_options, and get the mesh they name.
#pragma once
#include <string>

#include "args.hpp"
#include "mesh_options.hpp"
#include "render/render.hpp"
#include "scenes/host_mesh.hpp"

namespace q3d::sim {

// The words as typed; defaults are the demo's "best default mode".
struct render_request {
    std::string scene = "teapot";
    std::string mesh_file;  // set: load this file instead of a scene
    std::string shading = "adaptive";
    std::string format = "rgb888";
    std::string cull = "auto";
    std::string axis = "y";
    double yaw = default_mesh_yaw, pitch = default_mesh_pitch, roll = 0, distance = 0, fov = 40;
    bool camera_given = false;  // a camera option or --axis x|z: the orbit camera also for a --scene
    bool direction_given = false;  // --yaw, --pitch or --roll: the view is the user's, no face-on turn
    std::string view = "shaded";
    int k = 3;
    double budget = 1.0;
    int width = 240, height = 240;
    int band = 0;
    std::uint32_t seed = 1;
    bool reference = false;
    bool local_viewer = false;
    int fill_lights = 0;
    bool no_point_light = false;
    mesh_file_request file;  // how --mesh is read and reduced
    bool quiet = false;
};

// The largest image side accepted (the rasterizer's viewport limit is the library's business; this only
// keeps a typo from asking for gigabytes).
inline constexpr int max_image_side = 4096;

// Register --scene --mesh --shading --k --budget --size --format --band --cull --seed --reference, the
// mesh file's options (mesh_options.hpp), the camera (add_camera_options), and --view when `with_view`.
void add_render_options(arg_parser& p, render_request& r, bool with_view);
// --yaw --pitch --roll --distance --fov (render, animate and panel).
void add_camera_options(arg_parser& p, render_request& r);
// Checks the parser cannot do alone (--scene with --mesh, --k without combined, ...): returns an exit
// code to stop with, or -1; notes in r whether a camera option was given.
int check_render_request(const arg_parser& p, render_request& r);
// The library-facing options. --cull auto: back-face culling for built-in scenes and closed meshes; no
// culling and two-sided lighting for an open mesh (one with an edge not shared by exactly two faces).
render_options to_render_options(const render_request& r, const host_mesh& mesh);
// The scene or the mesh file, fitted. Loader warnings are printed (even with --quiet: they say precision
// was lost). False + err ("FILE:LINE: reason" for files).
bool load_request_mesh(const render_request& r, host_mesh& mesh, std::string& err);
// Print blank_warning (render/blank.hpp) when the frame is (almost) empty; true when it warned.
bool warn_blank(const std::string& what, const host_mesh& mesh, const render_options& opt, const image_rgb& img);
// What the output is called by default: the scene name or the mesh file's stem.
std::string request_stem(const render_request& r);

} // namespace q3d::sim
