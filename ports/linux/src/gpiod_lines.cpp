// ports/linux/src/gpiod_lines.cpp - see gpiod_lines.hpp. The two libgpiod APIs behind Q3D_GPIOD_MAJOR.
#include "q3d/ports/linux/gpiod_lines.hpp"

#include <cerrno>
#include <cstdio>
#include <gpiod.h>

#include "q3d/ports/linux/linux_errors.hpp"

#ifndef Q3D_GPIOD_MAJOR
#define Q3D_GPIOD_MAJOR 1
#endif

namespace q3d::ports::linux_io {
namespace {
constexpr const char* roles[3] = {"DC", "RESET", "backlight"};
constexpr int max_chips = 16;
} // namespace

#if Q3D_GPIOD_MAJOR >= 2

// libgpiod 2.x: chips opened by path, one line request per line.
static gpiod_chip* open_chip_by_label(const char* labels, char* err, std::size_t cap) {
    for (int i = 0; i < max_chips; ++i) {
        char path[32];
        std::snprintf(path, sizeof path, "/dev/gpiochip%d", i);
        gpiod_chip* chip = gpiod_chip_open(path);
        if (chip == nullptr) {
            if (errno == EACCES || errno == EPERM) {
                format_open_error(err, cap, path, errno, "gpio");
                return nullptr;
            }
            continue;
        }
        gpiod_chip_info* info = gpiod_chip_get_info(chip);
        const bool match = info != nullptr && label_matches(gpiod_chip_info_get_label(info), labels);
        if (info != nullptr) gpiod_chip_info_free(info);
        if (match) return chip;
        gpiod_chip_close(chip);
    }
    format_chip_not_found(err, cap, labels);
    return nullptr;
}

status gpiod_lines::request(int offset, const char* role, int slot) {
    gpiod_line_settings* settings = gpiod_line_settings_new();
    gpiod_line_config* config = gpiod_line_config_new();
    gpiod_request_config* req_cfg = gpiod_request_config_new();
    gpiod_line_request* req = nullptr;
    int err = ENOMEM;
    if (settings != nullptr && config != nullptr && req_cfg != nullptr) {
        gpiod_line_settings_set_direction(settings, GPIOD_LINE_DIRECTION_OUTPUT);
        gpiod_line_settings_set_output_value(settings, GPIOD_LINE_VALUE_ACTIVE);
        const unsigned int off = static_cast<unsigned int>(offset);
        if (gpiod_line_config_add_line_settings(config, &off, 1, settings) == 0) {
            gpiod_request_config_set_consumer(req_cfg, consumer_);
            req = gpiod_chip_request_lines(static_cast<gpiod_chip*>(chip_), req_cfg, config);
        }
        err = errno;
    }
    if (req_cfg != nullptr) gpiod_request_config_free(req_cfg);
    if (config != nullptr) gpiod_line_config_free(config);
    if (settings != nullptr) gpiod_line_settings_free(settings);
    if (req == nullptr) {
        format_line_error(err_, sizeof err_, role, offset, err);
        return status::bus_error;
    }
    handles_[slot] = req;
    return status::ok;
}

int gpiod_lines::set_value(void* self, line which, int value) {
    auto* g = static_cast<gpiod_lines*>(self);
    const int slot = static_cast<int>(which);
    auto* req = static_cast<gpiod_line_request*>(g->handles_[slot]);
    if (req == nullptr) return -ENOENT;
    const gpiod_line_value v = value != 0 ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE;
    return gpiod_line_request_set_value(req, static_cast<unsigned int>(g->offsets_[slot]), v) == 0 ? 0 : -errno;
}

void gpiod_lines::close() {
    for (void*& h : handles_) {
        if (h != nullptr) gpiod_line_request_release(static_cast<gpiod_line_request*>(h));
        h = nullptr;
    }
    if (chip_ != nullptr) gpiod_chip_close(static_cast<gpiod_chip*>(chip_));
    chip_ = nullptr;
}

#else

// libgpiod 1.6: chips opened by name, lines requested one by one.
static gpiod_chip* open_chip_by_label(const char* labels, char* err, std::size_t cap) {
    for (int i = 0; i < max_chips; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "gpiochip%d", i);
        gpiod_chip* chip = gpiod_chip_open_by_name(name);
        if (chip == nullptr) {
            if (errno == EACCES || errno == EPERM) {
                char path[40];
                std::snprintf(path, sizeof path, "/dev/%s", name);
                format_open_error(err, cap, path, errno, "gpio");
                return nullptr;
            }
            continue;
        }
        if (label_matches(gpiod_chip_label(chip), labels)) return chip;
        gpiod_chip_close(chip);
    }
    format_chip_not_found(err, cap, labels);
    return nullptr;
}

status gpiod_lines::request(int offset, const char* role, int slot) {
    gpiod_line* l = gpiod_chip_get_line(static_cast<gpiod_chip*>(chip_), static_cast<unsigned int>(offset));
    if (l == nullptr || gpiod_line_request_output(l, consumer_, 1) != 0) {
        format_line_error(err_, sizeof err_, role, offset, errno);
        return status::bus_error;
    }
    handles_[slot] = l;
    return status::ok;
}

int gpiod_lines::set_value(void* self, line which, int value) {
    auto* g = static_cast<gpiod_lines*>(self);
    auto* l = static_cast<gpiod_line*>(g->handles_[static_cast<int>(which)]);
    if (l == nullptr) return -ENOENT;
    return gpiod_line_set_value(l, value != 0 ? 1 : 0) == 0 ? 0 : -errno;
}

void gpiod_lines::close() {
    for (void*& h : handles_) {
        if (h != nullptr) gpiod_line_release(static_cast<gpiod_line*>(h));
        h = nullptr;
    }
    if (chip_ != nullptr) gpiod_chip_close(static_cast<gpiod_chip*>(chip_));
    chip_ = nullptr;
}

#endif

status gpiod_lines::open(const gpio_pins& pins) {
    close();
    err_[0] = '\0';
    consumer_ = pins.consumer;
    gpiod_chip* chip = open_chip_by_label(pins.chip_labels, err_, sizeof err_);
    if (chip == nullptr) return status::bus_error;
    chip_ = chip;
    const int wanted[3] = {pins.dc, pins.reset, pins.backlight};
    for (int i = 0; i < 3; ++i) {
        offsets_[i] = wanted[i];
        if (wanted[i] < 0) continue;
        const status s = request(wanted[i], roles[i], i);
        if (s != status::ok) {
            close();
            return s;
        }
    }
    return status::ok;
}

gpio_ops gpiod_lines::ops() {
    gpio_ops o;
    o.user = this;
    o.set = set_value;
    return o;
}

} // namespace q3d::ports::linux_io
