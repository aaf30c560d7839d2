// Band rendering: random triangle soups with depth (and 2D overlays on top) rendered in bands of H
// lines are bit-identical, colour and depth, to the full-frame render; render_bands' contract.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "q3d/band.hpp"
#include "q3d/depth.hpp"
#include "q3d/draw2d.hpp"
#include "q3d/font.hpp"
#include "q3d/raster/rasterize.hpp"
#include "q3d/raster/solid_shader.hpp"
#include "raster_support.hpp"

using namespace raster_test;
using q3d::status;

namespace {

constexpr int W = 240, H = 240;

struct soup_tri {
    q3d::screen_vertex<0> v[3];
    q3d::rgb565 color;
};

std::vector<soup_tri> make_soup(std::mt19937& rng, int sub_bits, int count) {
    const std::int64_t s = std::int64_t(1) << sub_bits;
    std::uniform_int_distribution<std::int64_t> centre(-30 * s, (W + 30) * s);
    std::uniform_int_distribution<int> size_log(0, 8), z(0, 65535), col(0, 0xFFFF);
    std::vector<soup_tri> out;
    for (int i = 0; i < count; ++i) {
        const std::int64_t size = (std::int64_t(1) << size_log(rng)) * s;
        std::uniform_int_distribution<std::int64_t> off(-size, size);
        const std::int64_t cx = centre(rng), cy = centre(rng);
        soup_tri t{};
        for (auto& v : t.v) v = sv(cx + off(rng), cy + off(rng), static_cast<std::uint16_t>(z(rng)));
        t.color = q3d::rgb565{static_cast<std::uint16_t>(col(rng))};
        out.push_back(t);
    }
    return out;
}

// The scene: triangles with depth into any band, then an overlay.
template <class Target>
status draw_scene(const std::vector<soup_tri>& soup, int sub_bits, Target& fb, q3d::depth_buffer* depth) {
    q3d::clear(fb, q3d::rgb565{0x1234});
    q3d::raster_config cfg;
    cfg.sub_bits = sub_bits;
    cfg.clip = fb.bounds();
    cfg.cull = q3d::cull_mode::none;
    for (const soup_tri& t : soup) {
        status st = status::ok;
        if (depth != nullptr) {
            q3d::solid_shader<Target, q3d::depth_buffer> sh(fb, *depth, t.color);
            st = q3d::rasterize_triangle(t.v[0], t.v[1], t.v[2], cfg, sh);
        } else {
            q3d::solid_shader<Target> sh(fb, t.color);
            st = q3d::rasterize_triangle(t.v[0], t.v[1], t.v[2], cfg, sh);
        }
        if (st != status::ok) return st;
    }
    q3d::draw_text(fb, 3, 117, "FPS 42\nq3d bands", q3d::rgb565{0xFFFF}, 2);
    return q3d::draw_line(fb, -50, 300, 290, -20, q3d::rgb565{0xF800});
}

TEST(RasterBands, BitIdenticalToFullFrame) {
    std::mt19937 rng(seed("RasterBands.Soup"));
    for (int sub_bits : {4, 6, 8}) {
        const std::vector<soup_tri> soup = make_soup(rng, sub_bits, 150);
        for (bool with_depth : {true, false}) {
            std::vector<q3d::rgb565> full(W * H);
            std::vector<std::uint16_t> full_z(W * H, 0xFFFF);
            q3d::framebuffer<q3d::rgb565> fb(full.data(), W, H);
            q3d::depth_buffer db(full_z.data(), W, H);
            ASSERT_EQ(draw_scene(soup, sub_bits, fb, with_depth ? &db : nullptr), status::ok);

            for (int band_lines : {1, 3, 8, 16, 240, 7, 100}) {
                std::vector<q3d::rgb565> band(static_cast<size_t>(W * band_lines));
                std::vector<std::uint16_t> band_z(static_cast<size_t>(W * band_lines));
                long mismatches = 0, z_mismatches = 0;
                int bands = 0, rows = 0;
                const status st = q3d::render_bands(
                    W, H, band_lines, band.data(), with_depth ? band_z.data() : nullptr,
                    [&](q3d::framebuffer<q3d::rgb565>& b, q3d::depth_buffer* d) {
                        EXPECT_EQ(d != nullptr, with_depth);
                        return draw_scene(soup, sub_bits, b, d);
                    },
                    [&](const q3d::framebuffer<q3d::rgb565>& b) {
                        ++bands;
                        for (int y = b.bounds().y0; y < b.bounds().y1; ++y, ++rows)
                            for (int x = 0; x < W; ++x) {
                                mismatches += b.at(x, y) != full[static_cast<size_t>(y * W + x)];
                                if (with_depth)
                                    z_mismatches += band_z[static_cast<size_t>((y - b.bounds().y0) * W + x)] !=
                                                    full_z[static_cast<size_t>(y * W + x)];
                            }
                        return status::ok;
                    });
                EXPECT_EQ(st, status::ok);
                EXPECT_EQ(rows, H);
                EXPECT_EQ(bands, (H + band_lines - 1) / band_lines);
                EXPECT_EQ(mismatches, 0) << "H " << band_lines << " sub_bits " << sub_bits;
                EXPECT_EQ(z_mismatches, 0) << "H " << band_lines << " sub_bits " << sub_bits;
            }
        }
    }
}

TEST(RasterBands, ContractErrorsAndEarlyStop) {
    std::vector<q3d::rgb565> band(W * 8);
    auto draw_ok = [](q3d::framebuffer<q3d::rgb565>&, q3d::depth_buffer*) { return status::ok; };
    auto done_ok = [](const q3d::framebuffer<q3d::rgb565>&) { return status::ok; };
    EXPECT_EQ(q3d::render_bands(W, H, 0, band.data(), nullptr, draw_ok, done_ok), status::bad_argument);
    EXPECT_EQ(q3d::render_bands(0, H, 8, band.data(), nullptr, draw_ok, done_ok), status::bad_argument);
    EXPECT_EQ(q3d::render_bands(W, -1, 8, band.data(), nullptr, draw_ok, done_ok), status::bad_argument);
    EXPECT_EQ(q3d::render_bands<q3d::rgb565>(W, H, 8, nullptr, nullptr, draw_ok, done_ok), status::bad_argument);
    int calls = 0;
    EXPECT_EQ(q3d::render_bands(
                  W, H, 8, band.data(), nullptr,
                  [&](q3d::framebuffer<q3d::rgb565>&, q3d::depth_buffer*) { return ++calls == 3 ? status::bus_error : status::ok; },
                  done_ok),
              status::bus_error);
    EXPECT_EQ(calls, 3);
    calls = 0;
    EXPECT_EQ(q3d::render_bands(W, H, 8, band.data(), nullptr, draw_ok,
                                [&](const q3d::framebuffer<q3d::rgb565>&) { return ++calls == 2 ? status::timeout : status::ok; }),
              status::timeout);
    EXPECT_EQ(calls, 2);
}

TEST(RasterBands, DepthClearedPerBandAndBandGeometry) {
    std::vector<q3d::gray8> band(10 * 4);
    std::vector<std::uint16_t> z(10 * 4, 7);
    int expect_y0 = 0;
    const status st = q3d::render_bands(
        10, 10, 4, band.data(), z.data(),
        [&](q3d::framebuffer<q3d::gray8>& b, q3d::depth_buffer* d) {
            EXPECT_EQ(b.bounds(), (q3d::rect{0, expect_y0, 10, expect_y0 + (expect_y0 == 8 ? 2 : 4)}));
            EXPECT_EQ(d->bounds(), b.bounds());
            for (int y = d->bounds().y0; y < d->bounds().y1; ++y)
                for (int x = 0; x < 10; ++x) {
                    EXPECT_EQ(d->at(x, y), 0xFFFF);
                    d->at(x, y) = 3;  // dirty it: the next band must be cleared again
                }
            expect_y0 += 4;
            return status::ok;
        },
        [](const q3d::framebuffer<q3d::gray8>&) { return status::ok; });
    EXPECT_EQ(st, status::ok);
    EXPECT_EQ(expect_y0, 12);
    EXPECT_EQ(q3d::band_bytes<q3d::rgb565>(240, 16, true), 240L * 16 * 4);
    EXPECT_EQ(q3d::band_bytes<q3d::rgb888>(320, 1, false), 320L * 3);
}

TEST(RasterBands, SolidShaderDepthTestIsStrict) {
    std::vector<q3d::gray8> px(16 * 16, q3d::gray8{0});
    std::vector<std::uint16_t> z(16 * 16);
    q3d::framebuffer<q3d::gray8> fb(px.data(), 16, 16);
    q3d::depth_buffer db(z.data(), 16, 16);
    db.clear();
    q3d::raster_config cfg;
    cfg.clip = fb.bounds();
    cfg.cull = q3d::cull_mode::none;
    auto tri = [&](std::uint16_t depth, std::uint8_t c) {
        q3d::solid_shader<q3d::framebuffer<q3d::gray8>, q3d::depth_buffer> sh(fb, db, q3d::gray8{c});
        return q3d::rasterize_triangle(sv(0, 0, depth), sv(16 * 16, 0, depth), sv(0, 16 * 16, depth), cfg, sh);
    };
    ASSERT_EQ(tri(1000, 1), status::ok);
    ASSERT_EQ(tri(1000, 2), status::ok);  // equal depth: fails the strict test
    EXPECT_EQ(px[0].v, 1);
    EXPECT_EQ(z[0], 1000);
    ASSERT_EQ(tri(999, 3), status::ok);
    EXPECT_EQ(px[0].v, 3);
    EXPECT_EQ(px[15 * 16 + 15].v, 0);  // outside the triangle: untouched
}

} // namespace
