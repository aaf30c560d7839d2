// A program that renders a lit triangle with Gouraud shading only (check_no_phong.cmake reads its
// symbols). Features 0: directional lights, a viewer at infinity, no specular term.
#include <cstdio>

#include "q3d/geometry/pipeline.hpp"
#include "q3d/shade/draw.hpp"

namespace {
const std::int16_t positions[] = {-8000, -8000, 0, 8000, -8000, 0, 0, 8000, 0};
const std::int16_t normals[] = {0, 0, 16384, 0, 0, 16384, 0, 0, 16384};
const std::uint16_t indices[] = {0, 1, 2};
q3d::rgb565 pixels[64 * 64];
} // namespace

int main() {
    using namespace q3d;
    mesh m;
    m.positions = positions;
    m.normals = normals;
    m.indices = indices;
    m.vertex_count = 3;
    m.triangle_count = 1;
    mat4 proj = identity4();
    shade::shade_transform st = shade::rigid_shade_transform(make_transform(m, identity4(), identity4(), proj));
    shade::light_set<1> ls;
    (void)ls.add(shade::light{});
    shade::material mat;
    mat.specular = {0, 0, 0};
    shade::lighting<1> lt;
    if (shade::prepare(ls, mat, 12, lt) != status::ok) return 1;
    framebuffer<rgb565> fb(pixels, 64, 64);
    draw_config cfg;
    cfg.width = cfg.height = 64;
    cfg.raster.clip = fb.bounds();
    cfg.raster.cull = cull_mode::none;
    const status s = shade::draw_gouraud<0>(m, st, cfg, lt, shade::no_specular{}, fb, static_cast<no_depth*>(nullptr));
    std::printf("%s %u\n", to_string(s), unsigned(pixels[32 * 64 + 32].v));
    return s == status::ok ? 0 : 1;
}
