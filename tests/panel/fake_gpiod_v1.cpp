// tests/panel/fake_gpiod_v1.cpp - a recording double of the libgpiod 1.6 calls q3d makes, compiled
// against the 1.6 header so the signatures are the real ones.
#include <gpiod.h>

#include <cerrno>
#include <memory>
#include <string>
#include <vector>

#include "fake_gpiod.hpp"

using q3d::test::fake_gpiod;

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

namespace q3d::test {
fake_gpiod_world& fake_gpiod() {
    static fake_gpiod_world w;
    if (w.api.empty()) w.api = "1.6";
    return w;
}
} // namespace q3d::test

extern "C" {

gpiod_chip* gpiod_chip_open(const char* path) {
    auto& w = fake_gpiod();
    if (w.open_errno != 0) return errno = w.open_errno, nullptr;
    for (const auto& c : w.chips) {
        if (c.path != path) continue;
        auto* chip = new gpiod_chip{c, {}};
        for (int i = 0; i < c.lines; ++i) chip->lines.push_back(std::make_unique<gpiod_line>());
        for (int i = 0; i < c.lines; ++i) *chip->lines[std::size_t(i)] = gpiod_line{chip, unsigned(i), false, {}};
        w.trace.push_back("open " + c.path);
        ++w.chips_open;
        return chip;
    }
    errno = ENOENT;
    return nullptr;
}

const char* gpiod_chip_label(gpiod_chip* chip) { return chip->spec.label.c_str(); }

gpiod_line* gpiod_chip_get_line(gpiod_chip* chip, unsigned int offset) {
    if (offset >= chip->lines.size()) return errno = EINVAL, nullptr;
    return chip->lines[offset].get();
}

int gpiod_line_request_output(gpiod_line* line, const char* consumer, int default_val) {
    auto& w = fake_gpiod();
    if (w.held.count(int(line->offset)) != 0) return errno = EBUSY, -1;
    line->requested = true;
    line->consumer = consumer;
    w.trace.push_back("request " + std::to_string(line->offset) + " out " + std::to_string(default_val) + " " + consumer);
    ++w.lines_held;
    return 0;
}

int gpiod_line_set_value(gpiod_line* line, int value) {
    auto& w = fake_gpiod();
    if (!line->requested) return errno = EPERM, -1;
    if (w.set_errno != 0) return errno = w.set_errno, -1;
    w.trace.push_back("set " + std::to_string(line->offset) + " " + std::to_string(value));
    return 0;
}

int gpiod_line_update(gpiod_line*) { return 0; }

const char* gpiod_line_consumer(gpiod_line* line) {
    auto& w = fake_gpiod();
    const auto it = w.held.find(int(line->offset));
    if (it != w.held.end()) return it->second.c_str();
    return line->requested ? line->consumer.c_str() : nullptr;
}

void gpiod_line_release(gpiod_line* line) {
    auto& w = fake_gpiod();
    if (!line->requested) return;
    line->requested = false;
    w.trace.push_back("release " + std::to_string(line->offset));
    --w.lines_held;
}

void gpiod_chip_close(gpiod_chip* chip) {
    auto& w = fake_gpiod();
    w.trace.push_back("close " + chip->spec.path);
    --w.chips_open;
    delete chip;
}

} // extern "C"
