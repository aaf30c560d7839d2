// A whole firmware program that renders with Gouraud shading only: a lit sphere in 8-line bands of a
// 240x240 frame, about 5 KiB of band RAM. check_objects.sh verifies that its linked image contains no
// Phong code (per-pixel normalisation, pow): a scene pays only for the features it uses.
#include <cstdint>

#include "fw_scene.hpp"

namespace {
constexpr int width = 240, height = 240, band_lines = 8;
fw::sphere_storage sphere;
fw::scene<0> sc;  // no t^n table: nothing of pow linked
q3d::rgb565 color_band[width * band_lines];
std::uint16_t depth_band[width * band_lines];
} // namespace

int main() {
    q3d::mesh m{};
    if (fw::build_sphere(sphere, m) != q3d::status::ok) return 2;
    if (fw::make_scene(sc, m, width, height, 0, 0, false) != q3d::status::ok) return 3;
    std::uint32_t sum = 0;
    const q3d::status s = q3d::draw_bands<q3d::shading::gouraud, 0>(
        sc, color_band, depth_band, band_lines, [&sum](const q3d::framebuffer<q3d::rgb565>& band) {
            for (int i = 0; i < band.width() * band.height(); ++i) sum += band.data()[i].v;
            return q3d::status::ok;
        });
    return s == q3d::status::ok && sum != 0 ? 0 : 1;
}
