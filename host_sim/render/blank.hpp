// host_sim/render/blank.hpp - never a silent blank: when a frame draws no pixel (or almost none), say
// why - every triangle culled, outside the view, below a pixel, seen edge-on or degenerate - and what to
// try; the same for a frame under 1 % drawn.
#pragma once
#include <cstddef>
#include <string>

#include "image/image.hpp"
#include "render/render.hpp"

namespace q3d::sim {

// Where each triangle of a frame goes (the first class that applies, in this order: degenerate,
// outside, smaller than a pixel, edge-on, culled, area under half a pixel (tiny too), visible).
struct frame_census {
    std::size_t triangles = 0;
    std::size_t degenerate = 0;  // collinear or repeated corners in the mesh itself
    std::size_t outside = 0;     // all corners beyond one clip plane (behind the eye, past far, off a side)
    std::size_t tiny = 0;        // longest projected edge under a pixel, or (after culling) area under half a
                                 // pixel: may miss every pixel centre
    std::size_t edge_on = 0;     // a real triangle seen (nearly) edge-on: under 2 pixels across (2 area /
                                 // longest edge) and 8 times longer than that
    std::size_t culled = 0;      // a back face with back-face culling on
    std::size_t visible = 0;     // the rest
};

// The classes, with the scene setup render() uses (the same camera and culling). False + err when the
// scene cannot be set up.
bool census_of(const host_mesh& mesh, const render_options& opt, frame_census& out, std::string& err);

// Pixels that are not the black background (shaded, normals, depth and overdraw views all keep 0 there).
std::size_t drawn_pixels(const image_rgb& img);

// A frame counts as blank when at most 1 pixel in 10,000 (and at most 4) is drawn.
bool looks_blank(std::size_t drawn, std::size_t total);

// "what: the frame is blank (...): of N triangles ...; try ..." for a warning line.
std::string blank_message(const std::string& what, std::size_t drawn, const frame_census& c);

// A frame counts as almost empty when under 1 % of its pixels are drawn.
bool looks_sparse(std::size_t drawn, std::size_t total);

// "what: the model covers N of M pixels (x %, under 1 %): of N triangles ...; try ...".
std::string sparse_message(const std::string& what, std::size_t drawn, std::size_t total, const frame_census& c);

// When `img` looks blank or almost empty, the warning text (with the census); else empty.
std::string blank_warning(const std::string& what, const host_mesh& mesh, const render_options& opt,
                          const image_rgb& img);

} // namespace q3d::sim
