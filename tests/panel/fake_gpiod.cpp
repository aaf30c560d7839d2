// tests/panel/fake_gpiod.cpp - the world of the libgpiod doubles and the recording both API versions
// share (fake_gpiod.hpp).
#include "fake_gpiod.hpp"

#include <cerrno>

namespace q3d::test {

fake_gpiod_world& fake_gpiod() {
    static fake_gpiod_world w;
    if (w.api.empty()) w.api = fake_gpiod_api;
    return w;
}

const fake_chip_spec* fake_open_chip(const char* path) {
    auto& w = fake_gpiod();
    if (w.open_errno != 0) return errno = w.open_errno, nullptr;
    for (const auto& c : w.chips) {
        if (c.path != path) continue;
        w.trace.push_back("open " + c.path);
        ++w.chips_open;
        return &c;
    }
    errno = ENOENT;
    return nullptr;
}

void fake_close_chip(const fake_chip_spec& chip) {
    auto& w = fake_gpiod();
    w.trace.push_back("close " + chip.path);
    --w.chips_open;
}

bool fake_request_output(unsigned int offset, int value, const std::string& consumer) {
    auto& w = fake_gpiod();
    if (w.held.count(int(offset)) != 0) return errno = EBUSY, false;
    w.trace.push_back("request " + std::to_string(offset) + " out " + std::to_string(value) + " " + consumer);
    ++w.lines_held;
    return true;
}

bool fake_set_value(unsigned int offset, int value) {
    auto& w = fake_gpiod();
    if (w.set_errno != 0) return errno = w.set_errno, false;
    w.trace.push_back("set " + std::to_string(offset) + " " + std::to_string(value));
    return true;
}

void fake_release(unsigned int offset) {
    auto& w = fake_gpiod();
    w.trace.push_back("release " + std::to_string(offset));
    --w.lines_held;
}

const char* fake_other_consumer(unsigned int offset) {
    const auto& held = fake_gpiod().held;
    const auto it = held.find(int(offset));
    return it != held.end() ? it->second.c_str() : nullptr;
}

} // namespace q3d::test
