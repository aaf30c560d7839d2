// A firmware-style translation unit that instantiates the public API, so that check_objects.sh sees
// the code of header-only templates as firmware would compile it.
#include <cstdint>

#include "q3d/fixed.hpp"
#include "q3d/mat.hpp"
#include "q3d/pixel.hpp"
#include "q3d/target.hpp"
#include "q3d/vec.hpp"

namespace fw {

std::int32_t fixed_ops(std::int32_t a, std::int32_t b) {
    const auto x = q3d::q16_16::from_raw(a), y = q3d::q16_16::from_raw(b);
    const auto n = q3d::q2_14::from_raw(static_cast<std::int16_t>(a));
    return (x * y).raw() + mul_sat(x, y).raw() + add_sat(x, y).raw() + n.convert<16, 16>().raw() +
           q3d::q16_16::ratio(a, b == 0 ? 1 : b).raw();
}

q3d::vec4_16 transform(const q3d::mat4& m, const q3d::mat4& n, q3d::vec4_16 v) { return (m * n) * v; }

void fill(q3d::rgb565* px, int w, int h) {
    q3d::framebuffer<q3d::rgb565> fb(px, w, h);
    if (q3d::is_ok(fb.validate())) fb.fill_span(0, 0, w, q3d::rgb565::from_rgb8(10, 20, 30));
}

} // namespace fw
