// apps/q3d-pi/main.cpp - q3d-pi: spin a lit scene on a Raspberry Pi SPI panel (docs/raspberry-pi.md).
#include "options.hpp"
#include "run.hpp"

int main(int argc, char** argv) {
    q3d::pi::options o;
    const int stop = q3d::pi::parse_options(argc, argv, o);
    if (stop >= 0) return stop;
    return q3d::pi::run(o);
}
