// q3d/scene.hpp - the front door: one object for a lit, framed mesh, one prepare, one draw.
//
//   q3d::scene<> sc;                       // one directional light, the default material, phong
//   sc.model = q3d::meshes::cube();        // any mesh (meshc output, meshes/icosphere.hpp, ...)
//   sc.yaw = 6000;                         // turn it (binary angles: 65536 a full turn)
//   sc.memory = {vertex_ram, sizeof vertex_ram, bins, bin_count};  // optional: the fast path (below)
//   status s = q3d::prepare(sc, 240, 240); // once per frame, after changing anything above
//   s = q3d::draw(sc, framebuffer, &depth); // or q3d::draw_bands(sc, band, depth_band, 16, send)
//
// What the scene holds (the fields before "filled by prepare" are the caller's to set):
//   model      the mesh; framed by its bounding sphere (geometry/fit.hpp), so its units never matter
//   camera     fov_y, fill (the share of the frame's narrower half the bounding sphere spans), and the
//              model's turn: yaw about y, then pitch about x, about the sphere's centre
//   lights     a light_set in view space (camera at the origin looking down -z); point-light positions
//              are in bounding radii (the framed model is the unit sphere, about `distance` in front)
//   material   shade::material; background: the colour draw_bands clears each band to
//   the dial   mode (flat .. adaptive), segment_k for combined, budget_q8 for adaptive, cull, sub_bits
//   memory     scene_memory: the caller's RAM for the fast path (below); empty: none
// prepare() fills st, lt, spec and cfg: exactly the inputs of the calls underneath (shade/draw.hpp),
// so a program that outgrows the scene calls shade::draw_phong<F>(sc.model, sc.st, sc.cfg, sc.lt, ...)
// with them; prepare(sc, width, height, xf) takes the caller's camera (a draw_transform) instead of
// the framing.
// cfg.raster.clip is left unset: every draw clips to its target (shade/draw_checks.hpp).
//
// The fast path: memory.vertices gets the vertex stage once per vertex per frame (frame_vertex.hpp:
// transform, lighting, outcode and projection), memory.bins the triangles binned by band, so a frame
// in bands costs about one full frame (band_frame.hpp). Size them from the mesh's counts:
//   alignas(4) std::uint8_t vertex_ram[q3d::scene_vertex_bytes(mesh_vertices, q3d::shading::phong)];
//   std::uint16_t bins[q3d::scene_bin_entries(mesh_triangles, 240, 16)];   // 240 rows in 16-line bands
// scene_vertex_bytes(n, mode, features) is exact for a fixed feature set; without features it covers
// any lighting, without a mode any mode. A full-frame draw uses vertices only; a draw into a band
// uses the bins too (without them every band re-runs the vertex stage). Bands must come in order
// within a frame (render_bands' order; a band at the frame's top starts a frame, and its height is
// the band height the bins are used for) and nothing may change between them. Without memory the
// draw still works and needs no RAM, at a cost: the vertex stage runs for every triangle corner, and
// in bands again in every band. x86-64, the bunny 240x240 RGB565 + depth in gouraud (bench_scene,
// callgrind, the command in bench/bench_scene.cpp): 11.76 M instructions a frame without memory,
// 5.38 M with it (shade::draw_gouraud with the same memory: 5.39 M); in 16-line bands 123.1 M
// without, 6.41 M with. RAM: bunny (1,839 vertices, 3,674 triangles) gouraud 73,560 bytes of
// vertices + 7,596 bytes of bins for 30 bands (docs/performance.md, "Vertex stage and bands").
// A draw writes the memory and the scene's band bookkeeping (mutable): one draw at a time per scene.
//
// Kernels and code size: draw(sc, ...) picks the mode at run time and so links all five kernels (16
// feature sets each, shade/select.hpp); draw<shading::gouraud>(sc, ...) links one mode and its 16
// feature sets; draw<shading::gouraud, 0>(sc, ...) links one kernel: the documented form for
// firmware, with the features its lighting needs (sc.lt.features after prepare; a kernel missing
// one draws status::unsupported, never a wrong light). hello.cpp and examples/firmware use it.
// Each kernel is linked with its band path (binning, the band walk), memory or not (one instantiation
// serves all three memory cases). A global scene is constant-initialized into .data, so its initial
// values (about sizeof(scene), most of it the t^n table) take flash; bench/m0/m0_bench.cpp builds its
// scene in place in .bss instead.
// Memory: the scene owns its t^n table, (2^SpecularBits + 1) * 2 bytes (2050 at the default 10 bits;
// SpecularBits = 0: no table, for scenes without specular light). Not copyable (the table points into
// it). Errors: prepare returns status::bad_argument for a mesh without positions or a size the
// framing or the lighting rejects (see fit.hpp, setup.hpp), unsupported for specular light with
// SpecularBits = 0. draw checks what prepare checked, as the mesh or the fields may have changed
// since (shade/draw_checks.hpp: null positions, buffers, units, features; the pipeline: indices,
// viewport, sub_bits), and the memory: vertices smaller than scene_vertex_bytes or not aligned to 4,
// bins smaller than the bands need: status::buffer_too_small / bad_argument, nothing drawn.
// Cost: prepare is per-frame setup (two passes over the vertices for the bounding sphere, cheaper than
// the draw's own vertex stage; the t^n table only when the shininess changes); draw is the kernel's.
#pragma once
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <utility>

#include "q3d/band.hpp"
#include "q3d/draw2d.hpp"
#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/fit.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/math/rotation.hpp"
#include "q3d/mesh.hpp"
#include "q3d/shade/draw.hpp"
#include "q3d/shade/rows.hpp"
#include "q3d/shade/select.hpp"
#include "q3d/shade/setup.hpp"
#include "q3d/shade/specular.hpp"
#include "q3d/status.hpp"

namespace q3d {

// rows_combined: combined along screen rows across triangle edges (shade/rows.hpp), with the
// caller's scene_memory::rows; directional lights and a viewer at infinity only.
enum class shading : std::uint8_t { flat, gouraud, phong, combined, adaptive, rows_combined };

// draw<Mode, Features>: the default takes the features from the prepared lighting, once per draw.
inline constexpr unsigned features_of_lighting = ~0u;

// The varyings a vertex of Mode carries with Features: the NV of its frame_vertex memory.
template <shading Mode, unsigned Features>
inline constexpr int mode_varyings = Mode == shading::flat      ? 0
                                     : Mode == shading::gouraud ? shade::gouraud_varyings
                                     : Mode == shading::adaptive ? shade::adaptive_varyings<Features>
                                                                 : shade::smooth_varyings<Features>;

namespace detail {
// The largest frame_vertex of Mode over the feature sets F within `features`.
template <shading Mode, unsigned... F>
[[nodiscard]] constexpr std::size_t vertex_entry_bytes(unsigned features, std::integer_sequence<unsigned, F...>) {
    std::size_t bytes = 0;
    const std::size_t entry[] = {sizeof(frame_vertex<mode_varyings<Mode, F>>)...};
    for (unsigned f = 0; f < sizeof...(F); ++f)
        if ((f & ~features) == 0 && entry[f] > bytes) bytes = entry[f];
    return bytes;
}
template <shading Mode>
[[nodiscard]] constexpr std::size_t vertex_entry_bytes(unsigned features) {
    return vertex_entry_bytes<Mode>(features, std::make_integer_sequence<unsigned, shade::kernel_features + 1>{});
}
} // namespace detail

// Bytes of scene_memory::vertices for a mesh of vertex_count vertices drawn in `mode` with a lighting
// whose features lie within `features` (the default: any lighting).
[[nodiscard]] constexpr std::size_t scene_vertex_bytes(std::uint32_t vertex_count, shading mode,
                                                       unsigned features = shade::kernel_features) {
    std::size_t entry = 0;
    switch (mode) {
    case shading::flat: entry = detail::vertex_entry_bytes<shading::flat>(features); break;
    case shading::gouraud: entry = detail::vertex_entry_bytes<shading::gouraud>(features); break;
    case shading::phong: entry = detail::vertex_entry_bytes<shading::phong>(features); break;
    case shading::combined: entry = detail::vertex_entry_bytes<shading::combined>(features); break;
    case shading::adaptive: entry = detail::vertex_entry_bytes<shading::adaptive>(features); break;
    case shading::rows_combined: entry = detail::vertex_entry_bytes<shading::rows_combined>(features); break;
    }
    return entry * vertex_count;
}

// The same for a scene whose mode is chosen at run time: the largest of every mode.
[[nodiscard]] constexpr std::size_t scene_vertex_bytes(std::uint32_t vertex_count) {
    std::size_t bytes = 0;
    for (const shading m : {shading::flat, shading::gouraud, shading::phong, shading::combined, shading::adaptive,
                            shading::rows_combined})
        if (scene_vertex_bytes(vertex_count, m) > bytes) bytes = scene_vertex_bytes(vertex_count, m);
    return bytes;
}

// uint16 entries of scene_memory::bins for a mesh of triangle_count triangles in a frame of `height`
// rows drawn in bands of band_lines rows (band_bin_entries of ceil(height / band_lines) bands).
[[nodiscard]] constexpr std::size_t scene_bin_entries(std::uint32_t triangle_count, int height, int band_lines) {
    return band_lines > 0 && height > 0 ? band_bin_entries(triangle_count, (height + band_lines - 1) / band_lines) : 0;
}

// The caller's RAM for the fast path (top of the file); all empty: no memory, the slow path.
struct scene_memory {
    void* vertices = nullptr;       // scene_vertex_bytes(...) bytes, aligned to 4
    std::size_t vertex_bytes = 0;   // bytes `vertices` holds
    std::uint16_t* bins = nullptr;  // scene_bin_entries(...) entries, or nullptr: bands without bins
    std::size_t bin_entries = 0;    // entries `bins` holds
    // shading::rows_combined only: its visibility pass's memory for the rows of one draw (a band, or
    // the frame), rows_buffer_bytes(width, band_lines, triangle_count); the draw sets rows.y0 itself.
    shade::rows_buffer rows{};
};

namespace detail {
// The band_frame of each vertex size the modes use, over scene_memory: which band of which frame the
// memory holds (the scene's bookkeeping, set by draw).
struct scene_bands {
    band_frame<0> f0{};
    band_frame<3> f3{};
    band_frame<6> f6{};
    int kernel = -1;  // the kernel (mode, features) whose frame is in progress (-1: none)
    int last_y0 = 0;  // the first row of the band drawn last
    template <int NV>
    band_frame<NV>& get() {
        static_assert(NV == 0 || NV == 3 || NV == 6, "a band_frame member for this NV");
        if constexpr (NV == 0) return f0;
        else if constexpr (NV == 3) return f3;
        else return f6;
    }
};
} // namespace detail

// One white-ish directional light from the upper left front, a white ambient light.
template <int MaxLights>
[[nodiscard]] constexpr shade::light_set<MaxLights> default_lights() {
    shade::light_set<MaxLights> ls{};
    shade::light l{};
    l.vector = {q16_16::from_int(-1), q16_16::from_int(1), q16_16::from_int(1)};
    l.color = {235, 235, 225};
    ls.add(l);
    return ls;
}

template <int MaxLights = 2, int SpecularBits = 10>
struct scene {
    static_assert(SpecularBits == 0 || (SpecularBits >= shade::min_specular_bits &&
                                         SpecularBits <= shade::max_specular_bits),
                  "SpecularBits: 0 (no table) or 5..15");
    scene() = default;
    scene(const scene&) = delete;
    scene& operator=(const scene&) = delete;

    mesh model{};
    binary_angle fov_y = degrees(40);
    q16_16 fill = q16_16::ratio(9, 10);
    std::uint16_t yaw = 0, pitch = 0;
    shade::light_set<MaxLights> lights = default_lights<MaxLights>();
    shade::material material{};
    rgb8 background{0, 0, 0};
    shading mode = shading::phong;
    int segment_k = 3;
    std::uint32_t budget_q8 = 256;
    cull_mode cull = cull_mode::back;
    int sub_bits = 4;

    // Filled by prepare().
    shade::shade_transform st{};
    shade::lighting<MaxLights> lt{};
    shade::specular_table spec{};
    draw_config cfg{};
    framing frame{};
    bounding_sphere bounds{};

    int spec_shininess = 0;  // the shininess the table holds (0: none yet)
    std::uint16_t spec_storage[SpecularBits > 0 ? (1 << SpecularBits) + 1 : 1]{};

    scene_memory memory{};                 // the caller's; set before drawing
    mutable detail::scene_bands bands{};   // set by draw: which band of which frame memory holds
};

namespace detail {

// The draw's config for a width x height target with the scene's dial.
template <int L, int B>
void prepare_config(scene<L, B>& sc, int width, int height) {
    sc.cfg = draw_config{};
    sc.cfg.width = width;
    sc.cfg.height = height;
    sc.cfg.raster.sub_bits = sc.sub_bits;
    sc.cfg.raster.cull = sc.cull;
}

template <int L, int B>
[[nodiscard]] status prepare_camera(scene<L, B>& sc, int width, int height) {
    if (width <= 0 || height <= 0) return status::bad_argument;
    if (mesh_bounding_sphere(sc.model, sc.bounds) != status::ok) return status::bad_argument;
    const q16_16 aspect = q16_16::ratio(width, height), zero{};
    if (frame_mesh(sc.bounds, sc.fov_y, aspect, sc.fill, sc.frame) != status::ok) return status::bad_argument;
    mat4 view{}, proj{};
    status s = look_at({zero, zero, sc.frame.distance}, {zero, zero, zero}, {zero, q16_16::one(), zero}, view);
    if (s == status::ok) s = perspective(sc.fov_y, aspect, sc.frame.near_plane, sc.frame.far_plane, proj);
    if (s != status::ok) return s;
    const mat4 turn = rotation_x(sc.pitch) * rotation_y(sc.yaw);
    sc.st = shade::rigid_shade_transform(make_fitted_transform(sc.frame, turn, view, proj));
    prepare_config(sc, width, height);
    return status::ok;
}

template <int L, int B>
[[nodiscard]] status prepare_lighting(scene<L, B>& sc) {
    const status s = shade::prepare(sc.lights, sc.material, sc.st.position_frac_bits, sc.lt);
    if (s != status::ok || (sc.lt.features & shade::feature_specular) == 0) return s;
    if constexpr (B == 0) {
        return status::unsupported;
    } else {
        if (sc.spec_shininess == sc.material.shininess) return status::ok;
        sc.spec_shininess = 0;
        const status t = shade::prepare_specular(sc.spec, sc.spec_storage, sizeof sc.spec_storage / sizeof sc.spec_storage[0],
                                                 B, sc.material.shininess);
        if (t == status::ok) sc.spec_shininess = sc.material.shininess;
        return t;
    }
}

} // namespace detail

// Frames the model for a width x height target and folds lights and material into the draw's inputs.
template <int L, int B>
[[nodiscard]] status prepare(scene<L, B>& sc, int width, int height) {
    const status s = detail::prepare_camera(sc, width, height);
    return s == status::ok ? detail::prepare_lighting(sc) : s;
}

// The same with the caller's camera instead of the framing: xf from make_transform(model, model
// matrix, view, projection) (geometry/transform.hpp; a rigid or uniformly scaled model matrix), so
// fov_y, fill, yaw and pitch are not used and no bounding sphere is computed; light positions are in
// xf's view space. For programs whose camera is their own (bench/m0/bench_scene.hpp).
template <int L, int B>
[[nodiscard]] status prepare(scene<L, B>& sc, int width, int height, const draw_transform& xf) {
    if (width <= 0 || height <= 0 || sc.model.positions == nullptr) return status::bad_argument;
    sc.st = shade::rigid_shade_transform(xf);
    detail::prepare_config(sc, width, height);
    return detail::prepare_lighting(sc);
}

namespace detail {

// The t^n table a flat or gouraud kernel of Features takes: none without feature_specular, so that
// kernel does not depend on the table's type (firmware without specular links nothing of it).
template <unsigned Features, int L, int B>
[[nodiscard]] decltype(auto) specular_of(const scene<L, B>& sc) {
    if constexpr ((Features & shade::feature_specular) == 0) return shade::no_specular{};
    else return (sc.spec);
}

// The mode's shade::draw_* with the scene's inputs and `memory` (a band_frame, shade/draw.hpp).
template <shading Mode, unsigned Features, int L, int B, class Target, class Depth, class Memory>
[[nodiscard]] status draw_kernel(const scene<L, B>& sc, Target& target, Depth* depth, Memory* memory) {
    if constexpr (Mode == shading::flat) {
        return shade::draw_flat<Features>(sc.model, sc.st, sc.cfg, sc.lt, specular_of<Features>(sc), target, depth,
                                          memory);
    } else if constexpr (Mode == shading::gouraud) {
        return shade::draw_gouraud<Features>(sc.model, sc.st, sc.cfg, sc.lt, specular_of<Features>(sc), target, depth,
                                             memory);
    } else if constexpr (Mode == shading::phong) {
        return shade::draw_phong<Features>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, target, depth, memory);
    } else if constexpr (Mode == shading::combined) {
        return shade::draw_combined<Features>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, target, depth, sc.segment_k,
                                              memory);
    } else if constexpr (Mode == shading::adaptive) {
        return shade::draw_adaptive<Features>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, target, depth, sc.budget_q8, 6,
                                              memory);
    } else {
        shade::rows_buffer rows = sc.memory.rows;  // over the rows this draw reaches
        rows.y0 = shade::drawn_rect(shade::target_clip(sc.cfg.raster.clip, target), sc.cfg).y0;
        return shade::draw_rows_combined<Features>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, target, depth, rows,
                                                   sc.segment_k, memory);
    }
}

// The band_frame for a draw of rows [rows.y0, rows.y1) by `kernel`: the frame in progress, or a new
// one when this band is not below the last (a new frame), or the kernel or the memory changed.
template <int NV, int L, int B>
[[nodiscard]] band_frame<NV>& band_frame_for(const scene<L, B>& sc, int kernel, frame_vertex<NV>* vertices,
                                             rect rows) {
    scene_bands& state = sc.bands;
    band_frame<NV>& bf = state.template get<NV>();
    const bool same = state.kernel == kernel && rows.y0 > state.last_y0 && bf.vertices == vertices &&
                      bf.bins == sc.memory.bins && bf.bin_entries == sc.memory.bin_entries;
    state.last_y0 = rows.y0;
    if (same) return bf;
    const int bottom = sc.cfg.viewport_y + sc.cfg.height, lines = rows.height();
    bf = band_frame<NV>{vertices, sc.memory.bins, lines, bottom > lines ? (bottom + lines - 1) / lines : 1,
                        sc.memory.bin_entries};
    state.kernel = kernel;
    return bf;
}

// Mode with Features through the scene's memory: none, the vertices (a full frame) or the vertices and
// the bins (a band; see the top of the file). Always as a band_frame (one without vertices is the
// per-corner loop, one without bins the frame_vertex loop, pipeline.hpp), so each kernel is
// instantiated once whatever the memory.
template <shading Mode, unsigned Features, int L, int B, class Target, class Depth>
[[nodiscard]] status draw_with_memory(const scene<L, B>& sc, Target& target, Depth* depth) {
    constexpr int NV = mode_varyings<Mode, Features>;
    const scene_memory& mem = sc.memory;
    band_frame<NV> frame{};
    band_frame<NV>* memory = &frame;
    if (mem.vertices != nullptr) {
        if (mem.vertex_bytes < sizeof(frame_vertex<NV>) * std::size_t(sc.model.vertex_count))
            return status::buffer_too_small;
        if (reinterpret_cast<std::uintptr_t>(mem.vertices) % alignof(frame_vertex<NV>) != 0) return status::bad_argument;
        frame.vertices = static_cast<frame_vertex<NV>*>(mem.vertices);
        const rect rows = shade::drawn_rect(shade::target_clip(sc.cfg.raster.clip, target), sc.cfg);
        const bool whole = rows.y0 <= sc.cfg.viewport_y && rows.y1 >= sc.cfg.viewport_y + sc.cfg.height;
        if (mem.bins != nullptr && !whole && !rows.empty() && shade::detail::valid_view(target))
            memory = &band_frame_for(sc, int(Mode) << 8 | int(Features), frame.vertices, rows);
        else if (!rows.empty())
            sc.bands.kernel = -1;  // the vertices get overwritten: no frame in progress
    }
    return draw_kernel<Mode, Features>(sc, target, depth, memory);
}

} // namespace detail

// One mode, compiled in; depth: a depth_buffer* (cleared by the caller) or nullptr for none.
// Features: a fixed feature set (one kernel linked), or features_of_lighting: the lighting's, picked
// once per draw (shade::with_features: every feature set linked).
template <shading Mode, unsigned Features = features_of_lighting, int L, int B, class Target, class Depth>
[[nodiscard]] status draw(const scene<L, B>& sc, Target& target, Depth* depth) {
    if constexpr (Features == features_of_lighting) {
        return shade::with_features(sc.lt.features,
                                    [&](auto f) { return draw<Mode, decltype(f)::value>(sc, target, depth); });
    } else {
        return detail::draw_with_memory<Mode, Features>(sc, target, depth);
    }
}

template <shading Mode, unsigned Features = features_of_lighting, int L, int B, class Target>
[[nodiscard]] status draw(const scene<L, B>& sc, Target& target, std::nullptr_t) {
    return draw<Mode, Features>(sc, target, static_cast<no_depth*>(nullptr));
}

// The mode chosen at run time (sc.mode): links every kernel.
template <int L, int B, class Target, class Depth>
[[nodiscard]] status draw(const scene<L, B>& sc, Target& target, Depth* depth) {
    switch (sc.mode) {
    case shading::flat: return draw<shading::flat>(sc, target, depth);
    case shading::gouraud: return draw<shading::gouraud>(sc, target, depth);
    case shading::phong: return draw<shading::phong>(sc, target, depth);
    case shading::combined: return draw<shading::combined>(sc, target, depth);
    case shading::adaptive: return draw<shading::adaptive>(sc, target, depth);
    case shading::rows_combined: return draw<shading::rows_combined>(sc, target, depth);
    }
    return status::bad_argument;
}

template <int L, int B, class Target>
[[nodiscard]] status draw(const scene<L, B>& sc, Target& target, std::nullptr_t) {
    return draw(sc, target, static_cast<no_depth*>(nullptr));
}

// The prepared frame in bands of band_lines rows (band.hpp): each band cleared to sc.background, the
// scene drawn (with depth when depth_band is not null), then done(const framebuffer<Format>&) -> status.
// draw_band(framebuffer<Format>&, depth_buffer* or no_depth*) -> status draws one band (draw_bands
// below passes draw or draw<Mode>); bit-identical to a full-frame draw for every band_lines.
template <class Format, int L, int B, class DrawFn, class DoneFn>
[[nodiscard]] status draw_bands_with(const scene<L, B>& sc, Format* color_band, std::uint16_t* depth_band,
                                     int band_lines, DrawFn&& draw_band, DoneFn&& done) {
    const Format bg = Format::from_rgb8(sc.background.r, sc.background.g, sc.background.b);
    return render_bands<Format>(
        sc.cfg.width, sc.cfg.height, band_lines, color_band, depth_band,
        [&](framebuffer<Format>& band, depth_buffer* z) {
            clear(band, bg);
            return z != nullptr ? draw_band(band, z) : draw_band(band, static_cast<no_depth*>(nullptr));
        },
        done);
}

// draw_bands(sc, ...): sc.mode at run time; draw_bands<shading::gouraud>(sc, ...): one mode linked;
// draw_bands<shading::gouraud, 0>(sc, ...): one kernel. With sc.memory's bins, each band draws only
// its own triangles (the top of the file).
template <class Format, int L, int B, class DoneFn>
[[nodiscard]] status draw_bands(const scene<L, B>& sc, Format* color_band, std::uint16_t* depth_band, int band_lines,
                                DoneFn&& done) {
    return draw_bands_with(sc, color_band, depth_band, band_lines,
                           [&](auto& band, auto* z) { return draw(sc, band, z); }, done);
}

template <shading Mode, unsigned Features = features_of_lighting, class Format, int L, int B, class DoneFn>
[[nodiscard]] status draw_bands(const scene<L, B>& sc, Format* color_band, std::uint16_t* depth_band, int band_lines,
                                DoneFn&& done) {
    return draw_bands_with(sc, color_band, depth_band, band_lines,
                           [&](auto& band, auto* z) { return draw<Mode, Features>(sc, band, z); }, done);
}

} // namespace q3d
