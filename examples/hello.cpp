// examples/hello.cpp - the shortest complete q3d program: a lit, turned cube into a 240x240 RGB565
// framebuffer, then its pixel count and CRC (and, with a file name, the image as a binary PPM).
#include <cstdint>
#include <cstdio>

#include "q3d/crc32.hpp"
#include "q3d/meshes/cube.hpp"
#include "q3d/scene.hpp"

static q3d::rgb565 pixels[240 * 240];
static std::uint16_t depth[240 * 240];

static void report(const char* ppm_path);

// One kernel linked: phong for the features the default light and material need (q3d/scene.hpp).
constexpr q3d::shading mode = q3d::shading::phong;
constexpr unsigned features = q3d::shade::feature_specular;

int main(int argc, char** argv) {
    q3d::framebuffer<q3d::rgb565> image(pixels, 240, 240);
    q3d::depth_buffer z(depth, 240, 240);
    z.clear();
    q3d::scene<> sc;
    sc.model = q3d::meshes::cube();
    sc.yaw = q3d::degrees(-30);
    sc.pitch = q3d::degrees(20);
    if (!q3d::is_ok(q3d::prepare(sc, 240, 240)) || !q3d::is_ok(q3d::draw<mode, features>(sc, image, &z))) return 1;
    report(argc > 1 ? argv[1] : nullptr);
    return 0;
}

// Not part of the hello: the CRC-32 of the little-endian pixels (q3d/crc32.hpp), and the optional PPM.
static void report(const char* ppm_path) {
    q3d::crc32 crc;
    int lit = 0;
    for (q3d::rgb565 p : pixels) {
        lit += p.v != 0;
        const std::uint8_t bytes[2] = {std::uint8_t(p.v & 0xFF), std::uint8_t(p.v >> 8)};
        crc.add(bytes, 2);
    }
    std::printf("hello: %d of %d pixels lit, crc32 %08x\n", lit, 240 * 240, static_cast<unsigned>(crc.value()));
    if (ppm_path == nullptr) return;
    std::FILE* f = std::fopen(ppm_path, "wb");
    if (f == nullptr) return;
    std::fprintf(f, "P6\n240 240\n255\n");
    for (q3d::rgb565 p : pixels) {
        const q3d::rgb8 c = p.to_rgb8();
        std::fputc(c.r, f), std::fputc(c.g, f), std::fputc(c.b, f);
    }
    std::fclose(f);
}
