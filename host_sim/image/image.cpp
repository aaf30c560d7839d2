// host_sim/image/image.cpp - PNG write/read through Debian's libstb, and image hashes.
#include "image/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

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

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

// Encode in memory, then write and close the file checking each step: stbi_write_png's own result does
// not see a failing flush or close (a full disk, /dev/full).
bool write_png_file(const std::string& path, int w, int h, int channels, const void* pixels, std::string& err) {
    std::vector<unsigned char> png;
    if (!stbi_write_png_to_func(append_bytes, &png, w, h, channels, pixels, w * channels)) {
        err = "cannot encode " + path + " as PNG";
        return false;
    }
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) {
        err = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    const bool written = std::fwrite(png.data(), 1, png.size(), f) == png.size() && std::fflush(f) == 0;
    const int write_errno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        err = "cannot write " + path + ": " + std::strerror(written ? errno : write_errno);
        return false;
    }
    return true;
}

} // namespace

bool write_png(const std::string& path, const image_rgb& img, std::string& err) {
    if (!valid_size(img.width, img.height, img.pixels.size(), err)) return false;
    static_assert(sizeof(rgb8) == 3, "rgb8 must be packed bytes for stb");
    return write_png_file(path, img.width, img.height, 3, img.pixels.data(), err);
}

bool write_png(const std::string& path, const image_gray& img, std::string& err) {
    if (!valid_size(img.width, img.height, img.pixels.size(), err)) return false;
    return write_png_file(path, img.width, img.height, 1, img.pixels.data(), err);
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
