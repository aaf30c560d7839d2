// tests/scene/render_support.hpp - a framed mesh drawn with gouraud into an RGB565 frame (vector), for
// the framing and front-door tests: the image as one array, plus its hash and covered-pixel count.
#pragma once
#include <cstdint>
#include <vector>

#include "q3d/depth.hpp"
#include "q3d/geometry/camera.hpp"
#include "q3d/geometry/fit.hpp"
#include "q3d/geometry/projection.hpp"
#include "q3d/math/rotation.hpp"
#include "q3d/shade/draw.hpp"
#include "q3d/shade/setup.hpp"
#include "q3d/target.hpp"

namespace q3d_test {

struct frame {
    int w = 0, h = 0;
    std::vector<q3d::rgb565> px;
    std::uint32_t hash() const {
        std::uint32_t x = 2166136261u;
        for (q3d::rgb565 p : px) x = (x ^ p.v) * 16777619u;
        return x;
    }
    int covered() const {
        int n = 0;
        for (q3d::rgb565 p : px) n += p.v != 0;
        return n;
    }
};

// The mesh framed (fill of the narrower half), turned about y then x, lit by one directional light.
inline q3d::status render_framed(const q3d::mesh& m, int w, int h, q3d::q16_16 fill, std::uint16_t yaw,
                                 std::uint16_t pitch, frame& out) {
    using namespace q3d;
    bounding_sphere b{};
    framing f{};
    mat4 view{}, proj{};
    const q16_16 aspect = q16_16::ratio(w, h);
    status s = mesh_bounding_sphere(m, b);
    if (s == status::ok) s = frame_mesh(b, degrees(40), aspect, fill, f);
    const q16_16 zero{};
    if (s == status::ok) s = look_at({zero, zero, f.distance}, {zero, zero, zero}, {zero, q16_16::one(), zero}, view);
    if (s == status::ok) s = perspective(degrees(40), aspect, f.near_plane, f.far_plane, proj);
    if (s != status::ok) return s;
    const shade::shade_transform st =
        shade::rigid_shade_transform(make_fitted_transform(f, rotation_x(pitch) * rotation_y(yaw), view, proj));
    shade::light_set<1> ls{};
    shade::light l{};
    l.vector = {q16_16::from_int(-1), q16_16::from_int(1), q16_16::from_int(1)};
    ls.add(l);
    shade::material mat{};
    mat.specular = {0, 0, 0};  // diffuse only: the gouraud<0> kernel below needs no feature
    shade::lighting<1> lt{};
    s = shade::prepare(ls, mat, st.position_frac_bits, lt);
    if (s != status::ok) return s;
    out.w = w;
    out.h = h;
    out.px.assign(std::size_t(w) * h, rgb565{});
    std::vector<std::uint16_t> z(std::size_t(w) * h, 0xFFFF);
    framebuffer<rgb565> fb(out.px.data(), w, h);
    depth_buffer db(z.data(), w, h);
    draw_config cfg{};
    cfg.width = w;
    cfg.height = h;
    cfg.raster.clip = fb.bounds();
    return shade::draw_gouraud<0>(m, st, cfg, lt, shade::no_specular{}, fb, &db);
}

} // namespace q3d_test
