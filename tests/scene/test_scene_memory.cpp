// The front door's fast path and checks (q3d/scene.hpp): the caller's memory (scene_memory) gives
// the pictures of the draw without it, full frame and in bands; memory or inputs that are wrong are
// statuses, never a wrong picture; one dispatch covers every feature bit a lighting sets.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "q3d/meshes/cube.hpp"
#include "q3d/meshes/icosphere.hpp"
#include "q3d/scene.hpp"
#include "scene_support.hpp"

namespace {

using q3d::shading;
using q3d::status;
constexpr shading all_modes[] = {shading::flat, shading::gouraud, shading::phong, shading::combined,
                                 shading::adaptive};
constexpr int W = 96, H = 80;

using q3d_test::fnv;
using q3d_test::sphere;

// A scene with a point light (6 varyings in the smooth modes) and its memory for bands of 7 lines.
struct fixture {
    sphere s;
    q3d::scene<2> sc;
    std::vector<std::uint32_t> vertex_ram;
    std::vector<std::uint16_t> bins;
    fixture() {
        sc.model = s.m;
        sc.yaw = 5000;
        sc.pitch = 1500;
        q3d::shade::light pt{};
        pt.kind = q3d::shade::light_kind::point;
        pt.vector = {q3d::q16_16::from_int(1), q3d::q16_16::from_int(1), q3d::q16_16::from_int(-1)};
        pt.color = {150, 120, 100};
        sc.lights.add(pt);
        EXPECT_EQ(q3d::prepare(sc, W, H), status::ok);
        vertex_ram.resize(q3d::scene_vertex_bytes(s.m.vertex_count) / 4);
        bins.resize(q3d::scene_bin_entries(s.m.triangle_count, H, 7));
    }
    void use_memory() { sc.memory = {vertex_ram.data(), vertex_ram.size() * 4, bins.data(), bins.size()}; }
};

template <class Scene>
status full_frame(const Scene& sc, std::vector<q3d::rgb565>& px, int w = W, int h = H) {
    px.assign(std::size_t(w) * std::size_t(h), q3d::rgb565{0});
    std::vector<std::uint16_t> z(px.size(), 0xFFFF);
    q3d::framebuffer<q3d::rgb565> fb(px.data(), w, h);
    q3d::depth_buffer db(z.data(), w, h);
    return q3d::draw(sc, fb, &db);
}

template <class Scene>
status banded(const Scene& sc, int lines, std::vector<q3d::rgb565>& glued) {
    std::vector<q3d::rgb565> band(W * std::size_t(lines));
    std::vector<std::uint16_t> zb(band.size());
    glued.clear();
    return q3d::draw_bands(sc, band.data(), zb.data(), lines, [&](const q3d::framebuffer<q3d::rgb565>& b) {
        glued.insert(glued.end(), b.data(), b.data() + W * b.height());
        return status::ok;
    });
}

// fn(mode) for every mode, first without memory, then with it.
template <class Fn>
void each_mode_without_and_with_memory(fixture& f, Fn&& fn) {
    for (const bool memory : {false, true}) {
        if (memory) f.use_memory();
        for (const shading mode : all_modes) {
            f.sc.mode = mode;
            fn(mode);
        }
    }
}

TEST(SceneMemory, SameImagesWithAndWithoutMemoryInEveryMode) {
    fixture f;
    for (const shading mode : all_modes) {
        f.sc.mode = mode;
        f.sc.memory = {};
        std::vector<q3d::rgb565> slow, fast, bands;
        ASSERT_EQ(full_frame(f.sc, slow), status::ok);
        f.use_memory();
        ASSERT_EQ(full_frame(f.sc, fast), status::ok);
        EXPECT_EQ(fnv(fast), fnv(slow)) << "mode " << int(mode);
        for (int frame = 0; frame < 2; ++frame) {  // the second frame starts again at the top band
            ASSERT_EQ(banded(f.sc, 7, bands), status::ok);
            EXPECT_EQ(fnv(bands), fnv(slow)) << "mode " << int(mode) << " frame " << frame;
        }
        f.sc.memory.bins = nullptr;  // bands with vertices only
        ASSERT_EQ(banded(f.sc, 16, bands), status::ok);
        EXPECT_EQ(fnv(bands), fnv(slow)) << "mode " << int(mode);
    }
}

TEST(SceneMemory, ATurnBetweenFramesAndAModeChangeReuseTheMemory) {
    fixture f;
    f.use_memory();
    for (const int yaw : {0, 9000, 20000}) {
        for (const shading mode : {shading::gouraud, shading::phong, shading::flat}) {
            f.sc.yaw = static_cast<std::uint16_t>(yaw);
            f.sc.mode = mode;
            ASSERT_EQ(q3d::prepare(f.sc, W, H), status::ok);
            std::vector<q3d::rgb565> bands, whole;
            ASSERT_EQ(banded(f.sc, 8, bands), status::ok);
            const q3d::scene_memory mem = f.sc.memory;
            f.sc.memory = {};
            ASSERT_EQ(full_frame(f.sc, whole), status::ok);
            f.sc.memory = mem;
            EXPECT_EQ(fnv(bands), fnv(whole)) << yaw << " " << int(mode);
        }
    }
}

TEST(SceneMemory, SizesFollowTheModeAndTheFeatures) {
    namespace sh = q3d::shade;
    EXPECT_EQ(q3d::scene_vertex_bytes(10, shading::flat), 10 * sizeof(q3d::frame_vertex<0>));
    EXPECT_EQ(q3d::scene_vertex_bytes(10, shading::gouraud), 10 * sizeof(q3d::frame_vertex<3>));
    EXPECT_EQ(q3d::scene_vertex_bytes(10, shading::phong, sh::feature_specular), 10 * sizeof(q3d::frame_vertex<3>));
    EXPECT_EQ(q3d::scene_vertex_bytes(10, shading::phong), 10 * sizeof(q3d::frame_vertex<6>));
    EXPECT_EQ(q3d::scene_vertex_bytes(10, shading::adaptive, 0), 10 * sizeof(q3d::frame_vertex<6>));
    EXPECT_EQ(q3d::scene_vertex_bytes(10), 10 * sizeof(q3d::frame_vertex<6>));
    EXPECT_EQ(q3d::scene_bin_entries(100, 240, 16), q3d::band_bin_entries(100, 15));
    EXPECT_EQ(q3d::scene_bin_entries(100, 240, 7), q3d::band_bin_entries(100, 35));
    EXPECT_EQ(q3d::scene_bin_entries(100, 240, 0), 0u);
}

// Bugs: bins too small for the frame's bands drew a picture with triangles missing and said ok; a
// vertex array too small, or not aligned, would be written past its end or misaligned.
TEST(SceneMemory, MemoryTooSmallIsAStatus) {
    fixture f;
    f.sc.mode = shading::phong;
    f.use_memory();
    f.sc.memory.bin_entries = q3d::scene_bin_entries(f.s.m.triangle_count, H, 8) - 1;
    std::vector<q3d::rgb565> px;
    EXPECT_EQ(banded(f.sc, 8, px), status::buffer_too_small);
    f.sc.memory.bin_entries = q3d::scene_bin_entries(f.s.m.triangle_count, H, 8);
    EXPECT_EQ(banded(f.sc, 8, px), status::ok);
    EXPECT_EQ(banded(f.sc, 4, px), status::buffer_too_small);  // more bands than the bins hold
    f.use_memory();
    f.sc.memory.vertex_bytes = q3d::scene_vertex_bytes(f.s.m.vertex_count, shading::phong, f.sc.lt.features) - 1;
    EXPECT_EQ(full_frame(f.sc, px), status::buffer_too_small);
    EXPECT_EQ(banded(f.sc, 8, px), status::buffer_too_small);
    f.use_memory();
    f.sc.mode = shading::gouraud;  // 3 varyings: room for the shifted start
    f.sc.memory.vertices = reinterpret_cast<std::uint8_t*>(f.vertex_ram.data()) + 2;
    f.sc.memory.vertex_bytes -= 4;
    EXPECT_EQ(full_frame(f.sc, px), status::bad_argument);
}

// Bug: a scene with lights.two_sided = true prepared ok and drew status::unsupported, because the
// run-time dispatch (shade::with_features) masked the feature_two_sided bit away.
TEST(SceneMemory, TwoSidedScenePreparesOkAndDrawsOk) {
    fixture f;
    f.sc.lights.two_sided = true;
    f.sc.cull = q3d::cull_mode::none;
    ASSERT_EQ(q3d::prepare(f.sc, W, H), status::ok);
    ASSERT_NE(f.sc.lt.features & q3d::shade::feature_two_sided, 0u);
    each_mode_without_and_with_memory(f, [&](shading mode) {
        std::vector<q3d::rgb565> px;
        EXPECT_EQ(full_frame(f.sc, px), status::ok) << "mode " << int(mode);
        int lit = 0;
        for (q3d::rgb565 p : px) lit += p.v != 0;
        EXPECT_GT(lit, W * H / 4) << "mode " << int(mode);
    });
    f.sc.lights.viewer = q3d::shade::viewer_kind::local;  // every bit at once
    ASSERT_EQ(q3d::prepare(f.sc, W, H), status::ok);
    EXPECT_EQ(f.sc.lt.features, q3d::shade::kernel_features);
    std::vector<q3d::rgb565> px;
    EXPECT_EQ(full_frame(f.sc, px), status::ok);
}

TEST(SceneMemory, OneKernelCompiledInIsTheRunTimeChoice) {
    fixture f;
    f.use_memory();
    f.sc.mode = shading::combined;
    std::vector<q3d::rgb565> runtime, fixed(W * H, q3d::rgb565{0});
    ASSERT_EQ(full_frame(f.sc, runtime), status::ok);
    std::vector<std::uint16_t> z(fixed.size(), 0xFFFF);
    q3d::framebuffer<q3d::rgb565> fb(fixed.data(), W, H);
    q3d::depth_buffer db(z.data(), W, H);
    constexpr unsigned F = q3d::shade::feature_specular | q3d::shade::feature_point_lights;
    ASSERT_EQ(f.sc.lt.features, F);
    ASSERT_EQ((q3d::draw<shading::combined, F>(f.sc, fb, &db)), status::ok);
    EXPECT_EQ(fnv(fixed), fnv(runtime));
    // A fixed feature set the lighting outgrows: refused, not drawn with the wrong light.
    EXPECT_EQ((q3d::draw<shading::combined, q3d::shade::feature_specular>(f.sc, fb, &db)), status::unsupported);
}

// Bug: draw did not check what prepare had checked; a mesh whose positions were cleared after prepare
// was read through a null pointer (UBSan: "load of null pointer", geometry/wide.hpp) in every mode.
TEST(SceneChecks, NullPositionsAfterPrepareAreRefusedInEveryMode) {
    fixture f;
    f.sc.model.positions = nullptr;
    each_mode_without_and_with_memory(f, [&](shading mode) {
        std::vector<q3d::rgb565> px;
        EXPECT_EQ(full_frame(f.sc, px), status::bad_argument) << "mode " << int(mode);
        EXPECT_EQ(banded(f.sc, 8, px), status::bad_argument) << "mode " << int(mode);
    });
}

TEST(SceneChecks, WhatPrepareRefusesDrawRefuses) {
    fixture f;
    f.use_memory();
    std::vector<q3d::rgb565> px;
    q3d::mesh m = f.sc.model;
    f.sc.model.indices = nullptr;
    EXPECT_EQ(full_frame(f.sc, px), status::bad_argument);
    f.sc.model = m;
    f.sc.model.vertex_count = 10;  // indices past the vertices
    EXPECT_EQ(full_frame(f.sc, px), status::bad_argument);
    f.sc.model = m;
    f.sc.cfg.raster.sub_bits = 99;
    EXPECT_EQ(full_frame(f.sc, px), status::bad_argument);
    EXPECT_EQ(banded(f.sc, 8, px), status::bad_argument);
    ASSERT_EQ(q3d::prepare(f.sc, W, H), status::ok);
    f.sc.cfg.width = 0;  // never prepared for a frame
    EXPECT_EQ(full_frame(f.sc, px), status::bad_argument);
    ASSERT_EQ(q3d::prepare(f.sc, W, H), status::ok);
    EXPECT_EQ(full_frame(f.sc, px), status::ok);
}

// Bug: a depth buffer smaller than the target clipped the draw to it and said ok: the rest of the
// target was left without the mesh.
TEST(SceneChecks, DepthBufferSmallerThanTheTargetIsAStatus) {
    fixture f;
    std::vector<q3d::rgb565> px(W * H);
    std::vector<std::uint16_t> zs(px.size(), 0xFFFF);
    q3d::framebuffer<q3d::rgb565> fb(px.data(), W, H);
    q3d::depth_buffer narrow(zs.data(), W / 2, H, W), short_rows(zs.data(), W, H - 1), band(zs.data(), W, 8, W, 8);
    for (const shading mode : all_modes) {
        f.sc.mode = mode;
        EXPECT_EQ(q3d::draw(f.sc, fb, &narrow), status::buffer_too_small);
        EXPECT_EQ(q3d::draw(f.sc, fb, &short_rows), status::buffer_too_small);
        EXPECT_EQ(q3d::draw(f.sc, fb, &band), status::buffer_too_small);
    }
    // A clip within the depth buffer is a draw it covers.
    f.sc.cfg.raster.clip = q3d::rect{0, 8, W, 16};
    EXPECT_EQ(q3d::draw(f.sc, fb, &band), status::ok);
}

} // namespace
