// host_sim/render/tradeoff.hpp - the speed/accuracy measurement behind `q3d-sim tradeoff`.
//
// The modes measured: flat, gouraud, phong, combined k = 1..6, adaptive at 0.5, 1, 2, 4, 8 LSB, and
// rows_combined k = 1..6 (shade/rows.hpp) where the scene's lighting lets it (mode_serves: no point
// light, no local viewer).
// measure_mode() draws one mode `frames` times into an RGB888 framebuffer with a depth buffer (each
// frame: clear colour and depth, then the draw; the vertex cache is reused), reports the median
// frame time (the thread's CPU time, so other load on the machine does not inflate it), and compares
// the last frame with the double reference.
#pragma once
#include <string>
#include <vector>

#include "image/image.hpp"
#include "image/metrics.hpp"
#include "render/draw_modes.hpp"

namespace q3d::sim {

struct tradeoff_mode {
    std::string label;  // short: f, g, p, c3, a1, ...
    std::string name;   // csv: flat, gouraud, phong, combined, adaptive
    mode_params params;
    int k = -1;            // -1: not applicable (csv cell empty)
    double budget = -1.0;  // < 0: not applicable
};

std::vector<tradeoff_mode> tradeoff_modes();

// Whether the scene's lighting can be drawn in the mode (rows_combined stores no positions).
bool mode_serves(const tradeoff_mode& m, const scene_setup& s);

struct tradeoff_row {
    std::string scene;
    tradeoff_mode mode;
    double ms_per_frame = 0.0;
    image_error err;
    image_rgb image;
};

// False + err on a library status.
bool measure_mode(const scene_setup& s, const tradeoff_mode& m, int frames, const image_rgb& reference,
                  tradeoff_row& out, std::string& err);

// The csv header and one line (no newline); the columns are fixed (tests and scripts read them).
const char* tradeoff_csv_header();
std::string tradeoff_csv_line(const tradeoff_row& r);

} // namespace q3d::sim
