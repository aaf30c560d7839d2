// The consumer project's program: uses the public API and checks a known result.
#include <cstdio>

#include "q3d/fixed.hpp"
#include "q3d/target.hpp"

bool library_calls_ok();  // library_calls.cpp

int main() {
    q3d::rgb565 pixels[4 * 2] = {};
    q3d::framebuffer<q3d::rgb565> fb(pixels, 4, 2);
    fb.fill_span(1, 1, 2, q3d::rgb565::from_rgb8(255, 255, 255));
    const q3d::q16_16 third = q3d::q16_16::ratio(1, 3);
    const bool ok = pixels[5].v == 0xFFFF && pixels[4].v == 0 && third.raw() == 21845 && library_calls_ok();
    std::printf("q3d consumer: %s\n", ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
