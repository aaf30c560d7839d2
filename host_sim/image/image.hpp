// host_sim/image/image.hpp - host-side images and PNG output (stb_image_write from libstb-dev).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "q3d/pixel.hpp"

namespace q3d::sim {

struct image_rgb {
    int width = 0, height = 0;
    std::vector<rgb8> pixels;  // row-major, width * height
    image_rgb() = default;
    image_rgb(int w, int h, rgb8 fill = {0, 0, 0}) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h), fill) {}
    rgb8& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    rgb8 at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

struct image_gray {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;
    image_gray() = default;
    image_gray(int w, int h, std::uint8_t fill = 0) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h), fill) {}
    std::uint8_t& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    std::uint8_t at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// Write a PNG; on failure return false and set err to a one-line reason.
bool write_png(const std::string& path, const image_rgb& img, std::string& err);
bool write_png(const std::string& path, const image_gray& img, std::string& err);
// Read an 8-bit RGB or gray PNG (gray is expanded to RGB); false and err on failure.
bool read_png(const std::string& path, image_rgb& img, std::string& err);

// FNV-1a 64 of the pixel bytes (and the size), for golden hashes of renders.
std::uint64_t hash(const image_rgb& img);
std::uint64_t hash(const image_gray& img);

} // namespace q3d::sim
