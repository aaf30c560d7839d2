// ports/linux/src/gpiod_lines.cpp - see gpiod_lines.hpp. The two libgpiod APIs behind Q3D_GPIOD_MAJOR,
// each as the same six small calls (namespace api), under one line logic.
#include "q3d/ports/linux/gpiod_lines.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <gpiod.h>

#include "q3d/ports/linux/linux_errors.hpp"

#ifndef Q3D_GPIOD_MAJOR
#define Q3D_GPIOD_MAJOR 1
#endif

namespace q3d::ports::linux_io {
namespace {

constexpr const char* roles[3] = {"DC", "RESET", "backlight"};
constexpr int max_chips = 16;

namespace api {
#if Q3D_GPIOD_MAJOR >= 2
// libgpiod 2.x: chips by path; one line request per line, through settings + line config + request config.
using chip_t = gpiod_chip;
using handle_t = gpiod_line_request;

chip_t* open_path(const char* path) { return gpiod_chip_open(path); }

void label_of(chip_t* chip, char* out, std::size_t cap) {
    gpiod_chip_info* info = gpiod_chip_get_info(chip);
    std::snprintf(out, cap, "%s", info != nullptr ? gpiod_chip_info_get_label(info) : "");
    if (info != nullptr) gpiod_chip_info_free(info);
}

// The request, or null with errno set.
handle_t* request_output(chip_t* chip, int offset, const char* consumer) {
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
            gpiod_request_config_set_consumer(req_cfg, consumer);
            req = gpiod_chip_request_lines(chip, req_cfg, config);
        }
        err = errno;
    }
    if (req_cfg != nullptr) gpiod_request_config_free(req_cfg);
    if (config != nullptr) gpiod_line_config_free(config);
    if (settings != nullptr) gpiod_line_settings_free(settings);
    errno = err;
    return req;
}

int set(handle_t* h, int offset, int value) {
    const gpiod_line_value v = value != 0 ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE;
    return gpiod_line_request_set_value(h, static_cast<unsigned int>(offset), v) == 0 ? 0 : -errno;
}

void consumer_of(chip_t* chip, int offset, char* out, std::size_t cap) {
    gpiod_line_info* info = gpiod_chip_get_line_info(chip, static_cast<unsigned int>(offset));
    const char* c = info != nullptr ? gpiod_line_info_get_consumer(info) : nullptr;
    std::snprintf(out, cap, "%s", c != nullptr ? c : "");
    if (info != nullptr) gpiod_line_info_free(info);
}

void release(handle_t* h) { gpiod_line_request_release(h); }
void close_chip(chip_t* chip) { gpiod_chip_close(chip); }
#else
// libgpiod 1.6: chips by path or name; lines requested one by one.
using chip_t = gpiod_chip;
using handle_t = gpiod_line;

chip_t* open_path(const char* path) { return gpiod_chip_open(path); }

void label_of(chip_t* chip, char* out, std::size_t cap) {
    const char* l = gpiod_chip_label(chip);
    std::snprintf(out, cap, "%s", l != nullptr ? l : "");
}

handle_t* request_output(chip_t* chip, int offset, const char* consumer) {
    gpiod_line* l = gpiod_chip_get_line(chip, static_cast<unsigned int>(offset));
    if (l == nullptr) return nullptr;
    return gpiod_line_request_output(l, consumer, 1) == 0 ? l : nullptr;
}

int set(handle_t* h, int, int value) { return gpiod_line_set_value(h, value != 0 ? 1 : 0) == 0 ? 0 : -errno; }

void consumer_of(chip_t* chip, int offset, char* out, std::size_t cap) {
    gpiod_line* l = gpiod_chip_get_line(chip, static_cast<unsigned int>(offset));
    const char* c = l != nullptr && gpiod_line_update(l) == 0 ? gpiod_line_consumer(l) : nullptr;
    std::snprintf(out, cap, "%s", c != nullptr ? c : "");
}

void release(handle_t* h) { gpiod_line_release(h); }
void close_chip(chip_t* chip) { gpiod_chip_close(chip); }
#endif
} // namespace api

bool is_chip_name(const char* s) { return std::strncmp(s, "gpiochip", 8) == 0 && s[8] >= '0' && s[8] <= '9'; }

} // namespace

// --chip PATH (/dev/gpiochip0), NAME (gpiochip0) or labels (comma-separated, first match wins).
status gpiod_lines::open_chip(const gpio_pins& pins) {
    const char* spec = pins.chip != nullptr && pins.chip[0] != '\0' ? pins.chip : pins.chip_labels;
    char path[64];
    if (spec[0] == '/' || is_chip_name(spec)) {
        std::snprintf(path, sizeof path, spec[0] == '/' ? "%s" : "/dev/%s", spec);
        chip_ = api::open_path(path);
        if (chip_ != nullptr) return status::ok;
        format_open_error(err_, sizeof err_, path, errno, "gpio");
        return status::bus_error;
    }
    char found[160] = {};
    std::size_t used = 0;
    for (int i = 0; i < max_chips; ++i) {
        std::snprintf(path, sizeof path, "/dev/gpiochip%d", i);
        api::chip_t* chip = api::open_path(path);
        if (chip == nullptr) {
            if (errno == EACCES || errno == EPERM) {
                format_open_error(err_, sizeof err_, path, errno, "gpio");
                return status::bus_error;
            }
            continue;
        }
        char label[64];
        api::label_of(chip, label, sizeof label);
        if (label_matches(label, spec)) {
            chip_ = chip;
            return status::ok;
        }
        api::close_chip(chip);
        if (used < sizeof found - 1) {
            const int k = std::snprintf(found + used, sizeof found - used, "%sgpiochip%d (%s)", used ? ", " : "", i, label);
            used += k > 0 ? static_cast<std::size_t>(k) : 0;
            if (used > sizeof found - 1) used = sizeof found - 1;
        }
    }
    format_chip_not_found(err_, sizeof err_, spec, found);
    return status::bus_error;
}

status gpiod_lines::request(int offset, const char* role, int slot) {
    api::handle_t* h = api::request_output(static_cast<api::chip_t*>(chip_), offset, consumer_);
    if (h == nullptr) {
        const int err = errno;
        char holder[64] = {};
        if (err == EBUSY) api::consumer_of(static_cast<api::chip_t*>(chip_), offset, holder, sizeof holder);
        format_line_error(err_, sizeof err_, role, offset, err, holder);
        return status::bus_error;
    }
    handles_[slot] = h;
    return status::ok;
}

int gpiod_lines::set_value(void* self, line which, int value) {
    auto* g = static_cast<gpiod_lines*>(self);
    const int slot = static_cast<int>(which);
    auto* h = static_cast<api::handle_t*>(g->handles_[slot]);
    if (h == nullptr) return -ENOENT;
    return api::set(h, g->offsets_[slot], value);
}

// Lines in the reverse order of their request, then the chip.
void gpiod_lines::close() {
    for (int i = 2; i >= 0; --i) {
        if (handles_[i] != nullptr) api::release(static_cast<api::handle_t*>(handles_[i]));
        handles_[i] = nullptr;
    }
    if (chip_ != nullptr) api::close_chip(static_cast<api::chip_t*>(chip_));
    chip_ = nullptr;
}

status gpiod_lines::open(const gpio_pins& pins) {
    close();
    err_[0] = '\0';
    consumer_ = pins.consumer;
    if (open_chip(pins) != status::ok) return status::bus_error;
    const int wanted[3] = {pins.dc, pins.reset, pins.backlight};
    for (int i = 0; i < 3; ++i) {
        offsets_[i] = wanted[i];
        if (wanted[i] < 0) continue;
        const status s = request(wanted[i], roles[i], i);
        if (s != status::ok) {
            close();  // nothing left half-open: the lines requested so far and the chip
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
