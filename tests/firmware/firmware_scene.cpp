// Renders a fixed scene in every shading mode (and the fixed-point core on a sweep) and prints one
// FNV-1a hash per result. check_cross.sh runs it on x86-64, aarch64, armhf (qemu-user) and on Cortex-M0
// / M4F (qemu-system-arm) and requires the same output everywhere: integer results are bit-identical.
#include <cstdint>

#include "fw_out.hpp"
#include "fw_scene.hpp"
#include "q3d/fixed.hpp"
#include "q3d/math/normalize.hpp"
#include "q3d/math/pow.hpp"
#include "q3d/math/rsqrt.hpp"

namespace {

constexpr int width = 96, height = 96, band_lines = 8;
fw::sphere_storage sphere;
fw::scene<> sc;
q3d::rgb565 color_band[width * band_lines];
std::uint16_t depth_band[width * band_lines];

std::uint64_t hash_math() {
    std::uint64_t h = fw_fnv_seed;
    for (std::int32_t a = -70000; a < 70000; a += 7) {
        const std::int32_t r = (q3d::q16_16::from_raw(a * 977) * q3d::q16_16::from_raw(a)).raw();
        const q3d::vec3_n n = q3d::normalize_n(a >> 2, (a * 3) >> 4, 1000 - (a >> 3));
        const std::uint32_t p = q3d::pow_unit_int(static_cast<std::uint32_t>(a < 0 ? -a : a) % 32769u, 37);
        const std::int32_t v[5] = {r, n.x.raw(), n.y.raw(), n.z.raw(), static_cast<std::int32_t>(p)};
        h = fw_fnv(h, v, sizeof v);
    }
    return h;
}

// One mode through the front door in bands, its hash printed.
template <q3d::shading Mode, unsigned F>
void print_render(const char* name) {
    std::uint64_t h = fw_fnv_seed;
    const q3d::status s = q3d::draw_bands<Mode, F>(sc, color_band, depth_band, band_lines,
                                                   [&h](const q3d::framebuffer<q3d::rgb565>& band) {
                                                       h = fw_fnv(h, band.data(),
                                                                  static_cast<std::uint32_t>(band.width() * band.height() * 2));
                                                       return q3d::status::ok;
                                                   });
    fw_print_hash(name, s == q3d::status::ok ? h : 0);
}

// Every mode with the scene's features fixed at compile time, as firmware with a fixed scene would.
template <unsigned F>
void print_modes() {
    using q3d::shading;
    sc.segment_k = 3;
    sc.budget_q8 = 256;
    print_render<shading::flat, F>("flat");
    print_render<shading::gouraud, F>("gouraud");
    print_render<shading::phong, F>("phong");
    print_render<shading::combined, F>("combined-k3");
    print_render<shading::adaptive, F>("adaptive-1lsb");
}

} // namespace

int main() {
    fw_print_hash("math", hash_math());
    q3d::mesh m{};
    if (fw::build_sphere(sphere, m) != q3d::status::ok) return 2;
    if (fw::make_scene(sc, m, width, height, 5000, 32, true) != q3d::status::ok) return 3;
    print_modes<q3d::shade::feature_specular | q3d::shade::feature_point_lights>();
    return 0;
}
