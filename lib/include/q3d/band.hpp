// q3d/band.hpp - render a frame in horizontal bands into caller-owned band buffers.
//
// render_bands(width, height, band_lines, color_band, depth_band, draw, done) renders a width x height
// frame as bands of band_lines rows (the last band may be shorter). For each band it
//   1. points a framebuffer<Format> at color_band with y0 = the band's first row (bounds() = the band),
//   2. clears the depth band to 0xFFFF (when depth_band is not null),
//   3. calls draw(framebuffer<Format>& band, depth_buffer* depth) -> status: render the whole scene,
//      clipped to band.bounds() (including any clear of the colour band: nothing is cleared for you);
//      depth is nullptr when depth_band is,
//   4. calls done(const framebuffer<Format>& band) -> status: consume the finished band (a panel
//      streams it).
// The first status other than ok from draw or done stops the frame and is returned.
// The rasterizer starts every triangle exactly at the band's first row and evaluates attributes from
// per-triangle planes, so the output is bit-identical to a full-frame render for every band_lines.
//
// Memory (caller-owned): color_band holds width * band_lines pixels, depth_band width * band_lines
// uint16_t. RAM per frame size and H: docs/performance.md.
//
// Bands nearly free: without more memory every band re-runs the whole draw (vertex stage, every
// triangle's set-up or reject). Give the draw inside `draw` a band_frame (geometry/band_frame.hpp:
// mesh.vertex_count frame_vertex entries + band_bin_entries(triangle_count, bands) uint16) and the
// first band runs the vertex stage once and bins the triangles by the first band they touch; every
// band then draws only its own triangles, bit-identical to the full frame. band_frame_bytes below is
// its RAM; docs/performance.md ("Vertex memory and bands") has the figures.
// Errors: bad_argument for non-positive sizes or a null color_band. Never allocates.
#pragma once
#include <cstdint>

#include "q3d/depth.hpp"
#include "q3d/geometry/band_frame.hpp"
#include "q3d/status.hpp"
#include "q3d/target.hpp"

namespace q3d {

// Bytes of band RAM for a width-pixel frame, band_lines rows, Format pixels, with or without depth.
template <class Format>
[[nodiscard]] constexpr long band_bytes(int width, int band_lines, bool with_depth) {
    const long px = static_cast<long>(width) * band_lines;
    return px * static_cast<long>(sizeof(Format)) + (with_depth ? px * 2 : 0);
}

// Bytes of a band_frame<NV> for a mesh of vertex_count vertices and triangle_count triangles in
// `bands` bands (bands = 0: the frame_vertex array alone, geometry once per vertex in a full frame).
template <int NV>
[[nodiscard]] constexpr long band_frame_bytes(std::uint32_t vertex_count, std::uint32_t triangle_count, int bands) {
    return static_cast<long>(vertex_count * sizeof(frame_vertex<NV>)) +
           (bands > 0 ? static_cast<long>(band_bin_entries(triangle_count, bands) * sizeof(std::uint16_t)) : 0);
}

template <class Format, class DrawFn, class BandFn>
[[nodiscard]] status render_bands(int width, int height, int band_lines, Format* color_band,
                                  std::uint16_t* depth_band, DrawFn&& draw, BandFn&& done) {
    if (width <= 0 || height <= 0 || band_lines <= 0 || color_band == nullptr) return status::bad_argument;
    for (int y0 = 0; y0 < height; y0 += band_lines) {
        const int rows = height - y0 < band_lines ? height - y0 : band_lines;
        framebuffer<Format> band(color_band, width, rows, width, y0);
        depth_buffer depth(depth_band, width, rows, width, y0);
        if (depth_band != nullptr) depth.clear(0xFFFF);
        status s = draw(band, depth_band != nullptr ? &depth : nullptr);
        if (s != status::ok) return s;
        s = done(static_cast<const framebuffer<Format>&>(band));
        if (s != status::ok) return s;
    }
    return status::ok;
}

} // namespace q3d
