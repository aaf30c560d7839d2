// tests/panel/fake_gpiod_v1.cpp - a recording double of the libgpiod 1.6 calls q3d makes, compiled
// against the 1.6 header so the signatures are the real ones; the recording is fake_gpiod.cpp's.
#include <gpiod.h>

#include <cerrno>
#include <memory>
#include <string>
#include <vector>

#include "fake_gpiod.hpp"

namespace fake = q3d::test;

struct gpiod_line {
    gpiod_chip* chip = nullptr;
    unsigned int offset = 0;
    bool requested = false;
    std::string consumer;
};

struct gpiod_chip {
    q3d::test::fake_chip_spec spec;
    std::vector<std::unique_ptr<gpiod_line>> lines;
};

const char* const q3d::test::fake_gpiod_api = "1.6";

extern "C" {

gpiod_chip* gpiod_chip_open(const char* path) {
    const fake::fake_chip_spec* spec = fake::fake_open_chip(path);
    if (spec == nullptr) return nullptr;
    auto* chip = new gpiod_chip{*spec, {}};
    for (int i = 0; i < chip->spec.lines; ++i)
        chip->lines.push_back(std::make_unique<gpiod_line>(gpiod_line{chip, unsigned(i), false, {}}));
    return chip;
}

const char* gpiod_chip_label(gpiod_chip* chip) { return chip->spec.label.c_str(); }

gpiod_line* gpiod_chip_get_line(gpiod_chip* chip, unsigned int offset) {
    if (offset >= chip->lines.size()) return errno = EINVAL, nullptr;
    return chip->lines[offset].get();
}

int gpiod_line_request_output(gpiod_line* line, const char* consumer, int default_val) {
    if (!fake::fake_request_output(line->offset, default_val, consumer)) return -1;
    line->requested = true;
    line->consumer = consumer;
    return 0;
}

int gpiod_line_set_value(gpiod_line* line, int value) {
    if (!line->requested) return errno = EPERM, -1;
    return fake::fake_set_value(line->offset, value) ? 0 : -1;
}

int gpiod_line_update(gpiod_line*) { return 0; }

const char* gpiod_line_consumer(gpiod_line* line) {
    if (const char* other = fake::fake_other_consumer(line->offset)) return other;
    return line->requested ? line->consumer.c_str() : nullptr;
}

void gpiod_line_release(gpiod_line* line) {
    if (!line->requested) return;
    line->requested = false;
    fake::fake_release(line->offset);
}

void gpiod_chip_close(gpiod_chip* chip) {
    fake::fake_close_chip(chip->spec);
    delete chip;
}

} // extern "C"
