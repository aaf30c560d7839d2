// Partial updates: after any random sequence of frames the glass shows the last frame (both
// strategies), and a frame with one small change costs a small fraction of a full frame.
// Seeded: the seed is printed; Q3D_SEED=N replays a run.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "panel/panel_bus.hpp"
#include "panel_scene.hpp"
#include "q3d/band.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/panels.hpp"
#include "q3d/ports/partial.hpp"

namespace {

using namespace q3d::ports;
using q3d::sim::image_rgb;

std::uint32_t test_seed() {
    const char* env = std::getenv("Q3D_SEED");
    const std::uint32_t seed = env != nullptr ? static_cast<std::uint32_t>(std::strtoul(env, nullptr, 0)) : 0x6A3Du;
    std::printf("partial-update sweep seed %u (replay with Q3D_SEED=%u)\n", seed, seed);
    return seed;
}

// A panel, its driver and a frame held in host memory that frames modify and send through a diff.
template <class F, class Diff>
struct rig {
    q3d::sim::virtual_panel panel;
    q3d::sim::panel_bus bus{panel};
    panel_driver<q3d::sim::panel_bus> drv;
    int w = 0, h = 0, band_lines;
    std::vector<F> frame, band;

    rig(const panel_config& cfg, orientation o, int lines)
        : panel(*q3d::sim::find_panel_model(cfg.controller, cfg.width, cfg.height)), drv(bus, cfg), band_lines(lines) {
        EXPECT_EQ(drv.init(o), q3d::status::ok);
        w = drv.width();
        h = drv.height();
        frame.assign(std::size_t(w) * std::size_t(h), F::from_rgb8(0, 0, 0));
        band.resize(std::size_t(w) * std::size_t(lines));
    }

    // Send the current frame band by band; returns the bytes it cost.
    std::uint32_t send(Diff& diff) {
        const std::uint32_t before = drv.stats().total();
        diff_band_sink<q3d::sim::panel_bus, Diff> sink(drv, diff);
        auto draw = [&](q3d::framebuffer<F>& b, q3d::depth_buffer*) {
            for (int y = b.bounds().y0; y < b.bounds().y1; ++y) b.write_span(0, y, w, &frame[std::size_t(y) * std::size_t(w)]);
            return q3d::status::ok;
        };
        EXPECT_EQ(q3d::render_bands<F>(w, h, band_lines, band.data(), nullptr, draw, sink.template callback<F>()),
                  q3d::status::ok);
        return drv.stats().total() - before;
    }

    void fill(q3d::rect r, F c) {
        q3d::framebuffer<F> fb(frame.data(), w, h);
        q3d::fill_rect(fb, r, c);
    }

    bool glass_shows_frame(const std::string& what) {
        const image_rgb want = q3d::test::expected_glass(q3d::test::to_image(frame.data(), w, h),
                                                         drv.current_orientation().rotation,
                                                         drv.current_orientation().mirror_x);
        const long d = q3d::test::first_difference(panel.glass(), want);
        EXPECT_EQ(d, -1) << what;
        EXPECT_TRUE(panel.errors().empty()) << panel.error_report();
        return d == -1;
    }
};

template <class F, class Diff, class MakeDiff>
void random_sequence(const panel_config& cfg, orientation o, int band_lines, std::mt19937& rng, MakeDiff make) {
    rig<F, Diff> r(cfg, o, band_lines);
    auto storage = make(r.w, r.h);
    Diff& diff = storage.diff;
    std::uniform_int_distribution<int> colour(0, 255);
    for (int frame = 0; frame < 12; ++frame) {
        const int edits = std::uniform_int_distribution<int>(0, 4)(rng);
        for (int e = 0; e < edits; ++e) {
            const int x0 = std::uniform_int_distribution<int>(-5, r.w - 1)(rng);
            const int y0 = std::uniform_int_distribution<int>(-5, r.h - 1)(rng);
            const int big = std::uniform_int_distribution<int>(0, 5)(rng) == 0 ? r.w : 12;
            const int x1 = x0 + std::uniform_int_distribution<int>(1, big)(rng);
            const int y1 = y0 + std::uniform_int_distribution<int>(1, big)(rng);
            r.fill({x0, y0, x1, y1}, F::from_rgb8(unsigned(colour(rng)), unsigned(colour(rng)), unsigned(colour(rng))));
        }
        if (frame == 7) r.frame[0] = F::from_rgb8(1, 2, 3);  // one pixel
        r.send(diff);
        if (!r.glass_shows_frame(std::string(cfg.controller) + " " + cfg.variant + " frame " + std::to_string(frame)))
            return;
    }
}

template <class F>
struct prev_storage {
    std::vector<F> prev;
    frame_diff<F> diff;
    prev_storage(int w, int h) : prev(std::size_t(w) * std::size_t(h)), diff(prev.data(), w, h) {}
};
template <class F>
struct hash_storage {
    std::vector<std::uint32_t> hashes;
    row_hash_diff<F> diff;
    hash_storage(int w, int h, int g)
        : hashes(std::size_t(row_hash_diff<F>::groups_for(h, g))), diff(hashes.data(), w, h, g) {}
};

TEST(PanelPartial, RandomFrameSequencesEndOnTheLastFrame) {
    std::mt19937 rng(test_seed());
    const std::pair<const panel_config*, orientation> cases[] = {
        {&st7789::panel_240x240, {0, false}}, {&st7789::panel_135x240, {1, true}},
        {&st7735::panel_80x160, {3, false}}, {&ili9341::panel_240x320, {2, false}}};
    for (const auto& [cfg, o] : cases) {
        random_sequence<q3d::rgb565_be, frame_diff<q3d::rgb565_be>>(
            *cfg, o, 16, rng, [](int w, int h) { return prev_storage<q3d::rgb565_be>(w, h); });
        random_sequence<q3d::rgb565_be, row_hash_diff<q3d::rgb565_be>>(
            *cfg, o, 16, rng, [](int w, int h) { return hash_storage<q3d::rgb565_be>(w, h, 1); });
        random_sequence<q3d::rgb565_be, row_hash_diff<q3d::rgb565_be>>(
            *cfg, o, 16, rng, [](int w, int h) { return hash_storage<q3d::rgb565_be>(w, h, 8); });
    }
    random_sequence<q3d::rgb666, frame_diff<q3d::rgb666>>(
        ili9488::panel_320x480, {1, false}, 20, rng, [](int w, int h) { return prev_storage<q3d::rgb666>(w, h); });
}

TEST(PanelPartial, OneSmallChangeSendsASmallFractionOfAFrame) {
    const panel_config& cfg = st7789::panel_240x240;
    const double full = 240.0 * 240.0 * 2.0;
    {
        rig<q3d::rgb565_be, frame_diff<q3d::rgb565_be>> r(cfg, {}, 16);
        prev_storage<q3d::rgb565_be> s(r.w, r.h);
        r.fill({0, 0, 240, 240}, q3d::rgb565_be::from_rgb8(0, 0, 255));
        const std::uint32_t first = r.send(s.diff);
        EXPECT_EQ(r.send(s.diff), 0u) << "an unchanged frame sends nothing";
        r.fill({100, 100, 110, 110}, q3d::rgb565_be::from_rgb8(255, 255, 0));
        const std::uint32_t small = r.send(s.diff);
        std::printf("frame_diff 240x240: first frame %u bytes, 10x10 change %u bytes (%.2f%% of %.0f)\n", first, small,
                    100.0 * small / full, full);
        EXPECT_LT(small, full * 0.01);
        EXPECT_TRUE(r.glass_shows_frame("frame_diff small change"));
    }
    {
        rig<q3d::rgb565_be, row_hash_diff<q3d::rgb565_be>> r(cfg, {}, 16);
        hash_storage<q3d::rgb565_be> s(r.w, r.h, 1);
        r.send(s.diff);
        r.fill({100, 100, 110, 110}, q3d::rgb565_be::from_rgb8(255, 255, 0));
        const std::uint32_t small = r.send(s.diff);
        std::printf("row_hash_diff 240x240 (1 row per hash, 960 B of RAM): 10x10 change %u bytes (%.2f%%)\n", small,
                    100.0 * small / full);
        EXPECT_LT(small, full * 0.05);
        EXPECT_TRUE(r.glass_shows_frame("row_hash_diff small change"));
    }
}

TEST(PanelPartial, RejectsMisalignedBandsAndBadSizes) {
    std::vector<std::uint32_t> hashes(30);
    row_hash_diff<q3d::rgb565_be> diff(hashes.data(), 240, 240, 8);
    q3d::sim::virtual_panel panel(*q3d::sim::find_panel_model("st7789", 240, 240));
    q3d::sim::panel_bus bus(panel);
    panel_driver<q3d::sim::panel_bus> drv(bus, st7789::panel_240x240);
    std::vector<q3d::rgb565_be> px(240 * 12);
    q3d::framebuffer<q3d::rgb565_be> odd(px.data(), 240, 12, 240, 4);  // starts inside a hash group
    EXPECT_EQ(diff.send_band(drv, odd), q3d::status::bad_argument);
    frame_diff<q3d::rgb565_be> none(nullptr, 240, 240);
    EXPECT_EQ(none.send_band(drv, odd), q3d::status::bad_argument);
}

} // namespace
