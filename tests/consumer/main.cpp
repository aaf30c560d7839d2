// The consumer project's program: calls real symbols of every target it links and checks known results.
#include <cstdio>

#include "q3d/fixed.hpp"
#include "q3d/ports/driver.hpp"
#include "q3d/ports/mock/recording_bus.hpp"
#include "q3d/ports/panels.hpp"
#include "q3d/target.hpp"
#ifdef Q3D_CONSUMER_LINUX
#include "q3d/ports/linux/transfer_plan.hpp"
#endif

bool library_calls_ok();  // library_calls.cpp

int main() {
    q3d::rgb565 pixels[4 * 2] = {};
    q3d::framebuffer<q3d::rgb565> fb(pixels, 4, 2);
    fb.fill_span(1, 1, 2, q3d::rgb565::from_rgb8(255, 255, 255));
    const q3d::q16_16 third = q3d::q16_16::ratio(1, 3);
    bool ok = pixels[5].v == 0xFFFF && pixels[4].v == 0 && third.raw() == 21845;
    // q3d::ports: a window on the recording bus is 11 bytes.
    std::uint16_t log[64];
    q3d::ports::recording_bus bus(log, 64);
    q3d::ports::panel_driver<q3d::ports::recording_bus> drv(bus, q3d::ports::st7789::panel_240x240);
    ok = ok && drv.set_window({0, 0, 10, 10}) == q3d::status::ok && bus.size() == 11;
#ifdef Q3D_CONSUMER_LINUX
    // q3d::port_linux: a function of the installed static library.
    ok = ok && q3d::ports::linux_io::parse_bufsiz("65536\n", 6) == 65536;
#endif
    // q3d::q3d's compiled code (lib/src), reached through the scene front door.
    ok = ok && library_calls_ok();
    std::printf("q3d consumer: %s\n", ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
