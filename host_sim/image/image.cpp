// host_sim/image/image.cpp - PNG write/read through Debian's libstb, and image hashes.
#include "image/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstring>

namespace q3d::sim {

namespace {

bool valid_size(int w, int h, std::size_t pixel_count, std::string& err) {
    if (w <= 0 || h <= 0 || pixel_count != std::size_t(w) * std::size_t(h)) {
        err = "image has no pixels or a size that does not match its data";
        return false;
    }
    return true;
}

// FNV-1a 64: simple, specified, the same on every host (golden hashes depend on it).
struct fnv1a64 {
    std::uint64_t h = 0xcbf29ce484222325ull;
    void byte(std::uint8_t b) { h = (h ^ b) * 0x100000001b3ull; }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) byte(static_cast<std::uint8_t>(v >> (8 * i)));
    }
};

} // namespace

bool write_png(const std::string& path, const image_rgb& img, std::string& err) {
    if (!valid_size(img.width, img.height, img.pixels.size(), err)) return false;
    static_assert(sizeof(rgb8) == 3, "rgb8 must be packed bytes for stb");
    if (!stbi_write_png(path.c_str(), img.width, img.height, 3, img.pixels.data(), img.width * 3)) {
        err = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    return true;
}

bool write_png(const std::string& path, const image_gray& img, std::string& err) {
    if (!valid_size(img.width, img.height, img.pixels.size(), err)) return false;
    if (!stbi_write_png(path.c_str(), img.width, img.height, 1, img.pixels.data(), img.width)) {
        err = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    return true;
}

bool read_png(const std::string& path, image_rgb& img, std::string& err) {
    int w = 0, h = 0, channels = 0;
    if (!stbi_info(path.c_str(), &w, &h, &channels)) {
        const char* why = stbi_failure_reason();
        err = path + ": cannot read the image (" + (why ? why : "unknown reason") + ")";
        return false;
    }
    if (stbi_is_16_bit(path.c_str())) {
        err = path + ": 16-bit images are not supported (8-bit RGB or gray only)";
        return false;
    }
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
    if (!data) {
        const char* why = stbi_failure_reason();
        err = path + ": cannot decode the image (" + (why ? why : "unknown reason") + ")";
        return false;
    }
    img = image_rgb(w, h);
    std::memcpy(img.pixels.data(), data, std::size_t(w) * std::size_t(h) * 3);
    stbi_image_free(data);
    return true;
}

std::uint64_t hash(const image_rgb& img) {
    fnv1a64 f;
    f.u32(static_cast<std::uint32_t>(img.width));
    f.u32(static_cast<std::uint32_t>(img.height));
    for (const rgb8& p : img.pixels) {
        f.byte(p.r);
        f.byte(p.g);
        f.byte(p.b);
    }
    return f.h;
}

std::uint64_t hash(const image_gray& img) {
    fnv1a64 f;
    f.u32(static_cast<std::uint32_t>(img.width));
    f.u32(static_cast<std::uint32_t>(img.height));
    for (std::uint8_t p : img.pixels) f.byte(p);
    return f.h;
}

} // namespace q3d::sim
