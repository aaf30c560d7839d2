// The combined method along screen rows (q3d/shade/rows.hpp) on the built-in scenes: k = 0 is phong
// pixel for pixel; k > 0 measured against the double reference; bands equal the full frame; the
// statuses of a buffer that does not fit and of lighting the pass cannot serve.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "image/metrics.hpp"
#include "q3d/depth.hpp"
#include "q3d/shade/draw.hpp"
#include "q3d/shade/rows.hpp"
#include "reference/reference.hpp"
#include "render/scene_setup.hpp"
#include "scenes/scenes.hpp"

using namespace q3d;
using namespace q3d::sim;

namespace {

constexpr unsigned F = shade::feature_specular;

// A rows_buffer over caller vectors: rows [y0, y0 + h) of a w-wide frame, `slots` triangle slots.
struct rows_memory {
    std::vector<std::int16_t> normals;
    std::vector<std::uint16_t> surfaces;
    std::vector<std::array<std::uint16_t, 3>> triangles;
    shade::rows_buffer buf;
    rows_memory(int w, int h, int y0, int slots)
        : normals(std::size_t(w) * std::size_t(h) * 3), surfaces(std::size_t(w) * std::size_t(h)),
          triangles(std::size_t(slots > 0 ? slots : 1)) {
        buf.normals = normals.data();
        buf.surfaces = surfaces.data();
        buf.triangles = reinterpret_cast<std::uint16_t(*)[3]>(triangles.data());
        buf.width = w;
        buf.height = h;
        buf.y0 = y0;
        buf.capacity = slots;
    }
};

struct frame {
    std::vector<rgb888> px;
    std::vector<std::uint16_t> z;
    framebuffer<rgb888> fb;
    depth_buffer depth;
    frame(int w, int h) : px(std::size_t(w) * std::size_t(h), rgb888{0, 0, 0}), z(px.size(), 0xFFFF),
                          fb(px.data(), w, h), depth(z.data(), w, h) {}
    image_rgb image(int w, int h) const {
        image_rgb img(w, h);
        for (std::size_t i = 0; i < px.size(); ++i) img.pixels[i] = px[i].to_rgb8();
        return img;
    }
};

void setup_scene(const std::string& name, bool point_light, scene_setup& s, host_mesh& m, int w = 240, int h = 240) {
    std::string err;
    ASSERT_TRUE(make_scene_mesh(name, 1, m, err)) << err;
    scene_params p;
    p.width = w;
    p.height = h;
    p.point_light = point_light;
    ASSERT_TRUE(make_scene_setup(m, p, s, err)) << err;
}

image_rgb draw_rows(const scene_setup& s, int k, int band_lines = 0) {
    const int w = s.cfg.width, h = s.cfg.height;
    frame f(w, h);
    const int lines = band_lines > 0 ? band_lines : h;
    rows_memory mem(w, lines, 0, int(s.mesh.triangle_count));
    for (int y0 = 0; y0 < h; y0 += lines) {
        draw_config c = s.cfg;
        c.raster.clip = rect{0, y0, w, std::min(h, y0 + lines)};
        mem.buf.y0 = y0;
        EXPECT_EQ(shade::draw_rows_combined<F>(s.mesh, s.st, c, s.lt, s.spec, f.fb, &f.depth, mem.buf, k), status::ok);
    }
    return f.image(w, h);
}

image_rgb draw_phong(const scene_setup& s) {
    const int w = s.cfg.width, h = s.cfg.height;
    frame f(w, h);
    EXPECT_EQ(shade::draw_phong<F>(s.mesh, s.st, s.cfg, s.lt, s.spec, f.fb, &f.depth), status::ok);
    return f.image(w, h);
}

} // namespace

TEST(ShadeRows, K0IsPhongPixelForPixel) {
    for (const std::string& name : scene_names()) {
        scene_setup s;
        host_mesh m;
        setup_scene(name, false, s, m);
        const image_error e = compare(draw_rows(s, 0), draw_phong(s));
        EXPECT_EQ(e.max_abs, 0) << name;
    }
}

// Rows of 2^k pixels across triangle edges, against the double reference (printed for the docs),
// and bands of 8 and 16 lines equal to the full frame. Fixed k interpolates across every kink of the
// normal field on its way, so its error grows with k faster than the per-triangle form's.
TEST(ShadeRows, SegmentsAlongRowsAgainstTheReference) {
    for (const char* name : {"sphere", "torus", "teapot", "bunny"}) {
        scene_setup s;
        host_mesh m;
        setup_scene(name, false, s, m);
        image_rgb ref;
        std::string err;
        ASSERT_TRUE(render_reference(s, ref, err)) << err;
        for (int k = 1; k <= 4; ++k) {
            const image_rgb full = draw_rows(s, k);
            const image_error e = compare(full, ref);
            std::printf("%-7s rows k=%d: max %d mean %.3f PSNR %.1f\n", name, k, e.max_abs, e.mean_abs, e.psnr_db);
            // Measured minima over the four scenes (bunny and teapot, where segments cross the most
            // triangle edges): 47.5, 39.8, 34.8, 29.3 dB at k = 1..4.
            const double floor_db[] = {0.0, 47.0, 39.5, 34.5, 29.0};
            EXPECT_GE(e.psnr_db, floor_db[k]) << name << " k " << k;
            if (k != 3) continue;
            for (int lines : {8, 16}) {
                EXPECT_EQ(compare(draw_rows(s, k, lines), full).max_abs, 0) << name << " " << lines;
            }
        }
    }
}

TEST(ShadeRows, BadBuffersAndLightingGetAStatus) {
    scene_setup s;
    host_mesh m;
    setup_scene("bunny", false, s, m);
    frame f(240, 240);
    rows_memory small(240, 100, 0, int(s.mesh.triangle_count));  // covers rows 0..99 only
    EXPECT_EQ(shade::draw_rows_combined<F>(s.mesh, s.st, s.cfg, s.lt, s.spec, f.fb, &f.depth, small.buf, 3),
              status::buffer_too_small);
    rows_memory few(240, 240, 0, 10);  // ten triangle slots for the bunny
    EXPECT_EQ(shade::draw_rows_combined<F>(s.mesh, s.st, s.cfg, s.lt, s.spec, f.fb, &f.depth, few.buf, 3),
              status::buffer_too_small);
    rows_memory none(240, 240, 0, 0);
    none.buf.normals = nullptr;
    EXPECT_EQ(shade::draw_rows_combined<F>(s.mesh, s.st, s.cfg, s.lt, s.spec, f.fb, &f.depth, none.buf, 3),
              status::buffer_too_small);
    scene_setup sp;
    host_mesh mp;
    setup_scene("bunny", true, sp, mp);  // a point light: the pass stores no positions
    rows_memory mem(240, 240, 0, int(sp.mesh.triangle_count));
    EXPECT_EQ(shade::draw_rows_combined<shade::all_features>(sp.mesh, sp.st, sp.cfg, sp.lt, sp.spec, f.fb, &f.depth,
                                                             mem.buf, 3),
              status::unsupported);
    EXPECT_EQ(shade::draw_rows_combined<F>(sp.mesh, sp.st, sp.cfg, sp.lt, sp.spec, f.fb, &f.depth, mem.buf, 3),
              status::unsupported);
}
