// A whole firmware program that renders with Gouraud shading only. check_objects.sh verifies that its
// linked image contains no Phong code (per-pixel normalisation, pow): "a scene pays only for the
// features it uses".
#include <cstdint>

#include "q3d/pixel.hpp"
#include "q3d/target.hpp"

namespace {
q3d::rgb565 band[240 * 8];
}

int main() {
    q3d::framebuffer<q3d::rgb565> fb(band, 240, 8);
    fb.fill_span(0, 0, 240, q3d::rgb565::from_rgb8(1, 2, 3));
    return band[5].v == 0 ? 1 : 0;
}
