// host_sim/render/draw_modes.hpp - one frame of a scene_setup in a shading mode, through lib/.
//
// draw_mode() picks the kernel once per draw (shade::with_features on the scene's needs) and calls the
// mode's shade::draw_* with the caller's caches; the tradeoff timer, render(), q3d-pi, the tests and
// the benchmarks all use it, so the time measured is the time of exactly what render() draws.
//
// The kernels behind it (every mode x feature set x pixel format) are the heaviest code of the build,
// so they are compiled once, in the library: draw_mode.cpp instantiates draw_mode for the formats of
// Q3D_SIM_HOST_FORMATS, and draw_mode_<mode>.cpp each mode's kernels (draw_in_mode.hpp), five files
// that build in parallel. A caller includes only the declarations below and compiles no kernel.
#pragma once
#include <vector>

#include "q3d/depth.hpp"
#include "q3d/pixel.hpp"
#include "q3d/shade/draw.hpp"
#include "q3d/shade/rows.hpp"
#include "q3d/target.hpp"
#include "render/render.hpp"
#include "q3d/shade/select.hpp"
#include "render/scene_setup.hpp"

// The pixel formats draw_mode is instantiated for: the simulator's four, and the big-endian RGB565 of
// the panels (q3d-pi, tests/panel).
#define Q3D_SIM_HOST_FORMATS(X) X(rgb565) X(rgb565_be) X(rgb888) X(gray8) X(rgb666)

namespace q3d::sim {

// Vertex caches for each varying count the modes use (mesh.vertex_count entries each), and the rows
// pass's memory (shade/rows.hpp), sized on first use by rows_for.
struct vertex_caches {
    std::vector<clip_vertex<0>> c0;
    std::vector<clip_vertex<3>> c3;
    std::vector<clip_vertex<6>> c6;
    std::vector<std::int16_t> row_normals;
    std::vector<std::uint16_t> row_surfaces, row_triangles;
    shade::rows_buffer rows;
    explicit vertex_caches(std::size_t n) : c0(n), c3(n), c6(n) {}
    // A rows_buffer over the whole w x h frame with a slot for each of `triangles`.
    shade::rows_buffer& rows_for(int w, int h, std::uint32_t triangles) {
        const std::size_t px = std::size_t(w) * std::size_t(h);
        if (row_surfaces.size() < px) {
            row_normals.assign(3 * px, 0);
            row_surfaces.assign(px, 0);
        }
        if (row_triangles.size() < 3 * std::size_t(triangles)) row_triangles.assign(3 * std::size_t(triangles), 0);
        rows.normals = row_normals.data();
        rows.surfaces = row_surfaces.data();
        rows.triangles = reinterpret_cast<std::uint16_t(*)[3]>(row_triangles.data());
        rows.width = w;
        rows.height = h;
        rows.y0 = 0;
        rows.capacity = int(triangles < std::uint32_t(shade::rows_max_slots) ? triangles : std::uint32_t(shade::rows_max_slots));
        return rows;
    }
    template <int NV>
    clip_vertex<NV>* get() {
        if constexpr (NV == 0) return c0.data();
        else if constexpr (NV == 3) return c3.data();
        else return c6.data();
    }
};

struct mode_params {
    shading_mode mode = shading_mode::adaptive;
    int k = 3;
    std::uint32_t budget_q8 = 256;  // adaptive: LSB << 8
    int adaptive_k_max = 6;
};

// The lib/-side parameters of render_options (render.cpp).
mode_params mode_params_of(const render_options& o);
scene_params scene_params_of(const render_options& o);

// One frame in mode mp.mode into a framebuffer of F (depth may be null); status::bad_argument for an
// unknown mode. F is one of Q3D_SIM_HOST_FORMATS.
template <class F>
status draw_mode(const scene_setup& s, const draw_config& cfg, const mode_params& mp, framebuffer<F>& target,
                 depth_buffer* depth, vertex_caches& vc);

// The same in the mode M (draw_mode_<mode>.cpp).
template <shading_mode M, class F>
status draw_in_mode(const scene_setup& s, const draw_config& cfg, const mode_params& mp, framebuffer<F>& target,
                    depth_buffer* depth, vertex_caches& vc);

} // namespace q3d::sim
