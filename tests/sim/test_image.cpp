// tests/sim/test_image.cpp - PNG round trips, hashes, comparison metrics and the heat map.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "image/image.hpp"
#include "image/metrics.hpp"

namespace {

using namespace q3d::sim;

std::string temp_path(const char* name) { return testing::TempDir() + name; }

image_rgb pattern(int w, int h) {
    image_rgb img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.at(x, y) = {static_cast<std::uint8_t>(x * 7 + y), static_cast<std::uint8_t>(y * 13),
                            static_cast<std::uint8_t>((x ^ y) & 0xFF)};
    return img;
}

TEST(SimPng, RgbRoundTripIsExact) {
    const image_rgb img = pattern(37, 23);
    std::string err;
    const std::string path = temp_path("q3d_rgb.png");
    ASSERT_TRUE(write_png(path, img, err)) << err;
    image_rgb back;
    ASSERT_TRUE(read_png(path, back, err)) << err;
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(hash(back), hash(img));
}

TEST(SimPng, GrayIsWrittenAsOneChannelAndReadBackAsRgb) {
    image_gray g(16, 4);
    for (std::size_t i = 0; i < g.pixels.size(); ++i) g.pixels[i] = static_cast<std::uint8_t>(i * 4);
    std::string err;
    const std::string path = temp_path("q3d_gray.png");
    ASSERT_TRUE(write_png(path, g, err)) << err;
    image_rgb back;
    ASSERT_TRUE(read_png(path, back, err)) << err;
    for (std::size_t i = 0; i < g.pixels.size(); ++i) {
        EXPECT_EQ(back.pixels[i].r, g.pixels[i]);
        EXPECT_EQ(back.pixels[i].g, g.pixels[i]);
        EXPECT_EQ(back.pixels[i].b, g.pixels[i]);
    }
}

TEST(SimPng, ErrorsSayWhy) {
    std::string err;
    image_rgb img;
    EXPECT_FALSE(read_png(temp_path("does-not-exist.png"), img, err));
    EXPECT_NE(err.find("does-not-exist.png"), std::string::npos);
    const std::string junk = temp_path("junk.png");
    std::FILE* f = std::fopen(junk.c_str(), "wb");
    std::fputs("not a png", f);
    std::fclose(f);
    EXPECT_FALSE(read_png(junk, img, err));
    EXPECT_FALSE(write_png("/nonexistent-dir/x.png", pattern(2, 2), err));
    EXPECT_FALSE(err.empty());
    EXPECT_FALSE(write_png(temp_path("empty.png"), image_rgb(), err));
}

TEST(SimHash, IsFnv1aOverSizeAndPixels) {
    // Pinned so golden hashes stay meaningful: a 1x1 black image.
    EXPECT_EQ(hash(image_rgb(1, 1)), 0x5d1ee66e34429d67ull) << std::hex << hash(image_rgb(1, 1));
    EXPECT_NE(hash(image_rgb(2, 1)), hash(image_rgb(1, 2)));
    image_rgb a = pattern(8, 8), b = a;
    b.at(3, 3).g ^= 1;
    EXPECT_NE(hash(a), hash(b));
}

TEST(SimCompare, IdenticalImages) {
    const image_rgb a = pattern(10, 10);
    const image_error e = compare(a, a);
    EXPECT_TRUE(std::isinf(e.psnr_db));
    EXPECT_EQ(e.max_abs, 0);
    EXPECT_EQ(e.mean_abs, 0.0);
    EXPECT_EQ(e.pct_pixels_over_1lsb, 0.0);
}

TEST(SimCompare, KnownDifferences) {
    image_rgb a(10, 10, {100, 100, 100}), b = a;
    b.at(0, 0) = {101, 100, 100};  // 1 LSB: not counted as "over 1"
    b.at(1, 0) = {100, 98, 100};   // 2 LSB green
    b.at(2, 0) = {100, 100, 90};   // 10 LSB blue
    const image_error e = compare(a, b);
    EXPECT_EQ(e.r.max_abs, 1);
    EXPECT_EQ(e.g.max_abs, 2);
    EXPECT_EQ(e.b.max_abs, 10);
    EXPECT_EQ(e.max_abs, 10);
    EXPECT_DOUBLE_EQ(e.r.mean_abs, 0.01);
    EXPECT_DOUBLE_EQ(e.g.mean_abs, 0.02);
    EXPECT_DOUBLE_EQ(e.b.mean_abs, 0.10);
    EXPECT_DOUBLE_EQ(e.mean_abs, 13.0 / 300.0);
    EXPECT_DOUBLE_EQ(e.pct_pixels_over_1lsb, 2.0);
    const double mse = (1.0 + 4.0 + 100.0) / 300.0;
    EXPECT_NEAR(e.psnr_db, 10 * std::log10(255.0 * 255.0 / mse), 1e-9);
}

TEST(SimCompare, SizeMismatchGivesZeroedResult) {
    const image_error e = compare(image_rgb(2, 2), image_rgb(3, 2));
    EXPECT_EQ(e.max_abs, 0);
    EXPECT_EQ(e.psnr_db, 0.0);
}

TEST(SimHeatmap, RampColours) {
    image_rgb a(6, 1, {50, 50, 50}), b = a;
    const int errors[6] = {0, 1, 2, 4, 6, 8};
    for (int x = 0; x < 6; ++x) b.at(x, 0).g = static_cast<std::uint8_t>(50 + errors[x]);
    const image_rgb h = heatmap(a, b);
    EXPECT_EQ(h.at(0, 0), (q3d::rgb8{0, 0, 0}));
    EXPECT_EQ(h.at(1, 0), (q3d::rgb8{0, 0, 255}));
    EXPECT_EQ(h.at(2, 0).g, 200);
    EXPECT_EQ(h.at(3, 0), (q3d::rgb8{255, 255, 0}));
    EXPECT_EQ(h.at(4, 0), (q3d::rgb8{255, 140, 0}));
    EXPECT_EQ(h.at(5, 0), (q3d::rgb8{255, 0, 0}));
}

} // namespace
