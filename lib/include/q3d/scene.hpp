// q3d/scene.hpp - the front door: one object for a lit, framed mesh, one prepare, one draw.
//
//   q3d::scene<> sc;                       // one directional light, the default material, phong
//   sc.model = q3d::meshes::cube();        // any mesh (meshc output, meshes/icosphere.hpp, ...)
//   sc.yaw = 6000;                         // turn it (binary angles: 65536 a full turn)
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
// prepare() fills st, lt, spec and cfg: exactly the inputs of the calls underneath (shade/draw.hpp),
// so a program that outgrows the scene calls shade::draw_phong<F>(sc.model, sc.st, sc.cfg, sc.lt, ...)
// with them. cfg.raster.clip is left unset: every draw clips to its target (shade/draw_checks.hpp).
//
// Code size: draw(sc, ...) picks the mode at run time and so links all five kernels (8 feature sets
// each); draw<shading::gouraud>(sc, ...) links one mode, draw<shading::gouraud, 0>(sc, ...) one kernel.
// Memory: the scene owns its t^n table, (2^SpecularBits + 1) * 2 bytes (2050 at the default 10 bits;
// SpecularBits = 0: no table, for scenes without specular light). Not copyable (the table points into
// it). Errors: prepare returns status::bad_argument for a mesh without positions or a size the
// framing or the lighting rejects (see fit.hpp, setup.hpp), unsupported for specular light with
// SpecularBits = 0; draw returns what the draw underneath returns.
// Cost: prepare is per-frame setup (two passes over the vertices for the bounding sphere, cheaper than
// the draw's own vertex stage; the t^n table only when the shininess changes); draw is the kernel's.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/band.hpp"
#include "q3d/draw2d.hpp"
#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/fit.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/math/rotation.hpp"
#include "q3d/mesh.hpp"
#include "q3d/shade/draw.hpp"
#include "q3d/shade/select.hpp"
#include "q3d/shade/setup.hpp"
#include "q3d/shade/specular.hpp"
#include "q3d/status.hpp"

namespace q3d {

enum class shading : std::uint8_t { flat, gouraud, phong, combined, adaptive };

// draw<Mode, Features>: the default takes the features from the prepared lighting, once per draw.
inline constexpr unsigned features_of_lighting = ~0u;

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
};

namespace detail {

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
    sc.cfg = draw_config{};
    sc.cfg.width = width;
    sc.cfg.height = height;
    sc.cfg.raster.sub_bits = sc.sub_bits;
    sc.cfg.raster.cull = sc.cull;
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

// One mode, compiled in; depth: a depth_buffer* (cleared by the caller) or nullptr for none.
template <shading Mode, unsigned Features = features_of_lighting, int L, int B, class Target, class Depth>
[[nodiscard]] status draw(const scene<L, B>& sc, Target& target, Depth* depth) {
    if constexpr (Features == features_of_lighting) {
        return shade::with_features(sc.lt.features,
                                    [&](auto f) { return draw<Mode, decltype(f)::value>(sc, target, depth); });
    } else if constexpr (Mode == shading::flat) {
        return shade::draw_flat<Features>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, target, depth);
    } else if constexpr (Mode == shading::gouraud) {
        return shade::draw_gouraud<Features>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, target, depth);
    } else if constexpr (Mode == shading::phong) {
        return shade::draw_phong<Features>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, target, depth);
    } else if constexpr (Mode == shading::combined) {
        return shade::draw_combined<Features>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, target, depth, sc.segment_k);
    } else {
        return shade::draw_adaptive<Features>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, target, depth, sc.budget_q8);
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

// draw_bands(sc, ...): sc.mode at run time; draw_bands<shading::gouraud>(sc, ...): one mode linked.
template <class Format, int L, int B, class DoneFn>
[[nodiscard]] status draw_bands(const scene<L, B>& sc, Format* color_band, std::uint16_t* depth_band, int band_lines,
                                DoneFn&& done) {
    return draw_bands_with(sc, color_band, depth_band, band_lines,
                           [&](auto& band, auto* z) { return draw(sc, band, z); }, done);
}

template <shading Mode, class Format, int L, int B, class DoneFn>
[[nodiscard]] status draw_bands(const scene<L, B>& sc, Format* color_band, std::uint16_t* depth_band, int band_lines,
                                DoneFn&& done) {
    return draw_bands_with(sc, color_band, depth_band, band_lines,
                           [&](auto& band, auto* z) { return draw<Mode>(sc, band, z); }, done);
}

} // namespace q3d
