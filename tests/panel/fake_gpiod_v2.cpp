// tests/panel/fake_gpiod_v2.cpp - a recording double of the libgpiod 2.x calls q3d makes, compiled
// against the 2.x header (the 2.2.4 copy beside the repository) so the signatures are the real ones;
// the recording is fake_gpiod.cpp's.
#include <gpiod.h>

#include <cerrno>
#include <string>
#include <vector>

#include "fake_gpiod.hpp"

namespace fake = q3d::test;

struct gpiod_chip {
    q3d::test::fake_chip_spec spec;
};
struct gpiod_chip_info {
    std::string label;
};
struct gpiod_line_info {
    std::string consumer;
};
struct gpiod_line_settings {
    gpiod_line_direction direction = GPIOD_LINE_DIRECTION_AS_IS;
    gpiod_line_value value = GPIOD_LINE_VALUE_INACTIVE;
};
struct gpiod_line_config {
    std::vector<unsigned int> offsets;
    gpiod_line_settings settings;
};
struct gpiod_request_config {
    std::string consumer;
};
struct gpiod_line_request {
    unsigned int offset = 0;
};

const char* const q3d::test::fake_gpiod_api = "2.x";

extern "C" {

gpiod_chip* gpiod_chip_open(const char* path) {
    const fake::fake_chip_spec* spec = fake::fake_open_chip(path);
    return spec != nullptr ? new gpiod_chip{*spec} : nullptr;
}

void gpiod_chip_close(gpiod_chip* chip) {
    fake::fake_close_chip(chip->spec);
    delete chip;
}

gpiod_chip_info* gpiod_chip_get_info(gpiod_chip* chip) { return new gpiod_chip_info{chip->spec.label}; }
const char* gpiod_chip_info_get_label(gpiod_chip_info* info) { return info->label.c_str(); }
void gpiod_chip_info_free(gpiod_chip_info* info) { delete info; }

gpiod_line_info* gpiod_chip_get_line_info(gpiod_chip*, unsigned int offset) {
    const char* other = fake::fake_other_consumer(offset);
    return new gpiod_line_info{other != nullptr ? other : ""};
}
const char* gpiod_line_info_get_consumer(gpiod_line_info* info) {
    return info->consumer.empty() ? nullptr : info->consumer.c_str();
}
void gpiod_line_info_free(gpiod_line_info* info) { delete info; }

gpiod_line_settings* gpiod_line_settings_new(void) { return new gpiod_line_settings{}; }
int gpiod_line_settings_set_direction(gpiod_line_settings* s, gpiod_line_direction d) {
    s->direction = d;
    return 0;
}
int gpiod_line_settings_set_output_value(gpiod_line_settings* s, gpiod_line_value v) {
    s->value = v;
    return 0;
}
void gpiod_line_settings_free(gpiod_line_settings* s) { delete s; }

gpiod_line_config* gpiod_line_config_new(void) { return new gpiod_line_config{}; }
int gpiod_line_config_add_line_settings(gpiod_line_config* c, const unsigned int* offsets, size_t n,
                                        gpiod_line_settings* s) {
    c->offsets.assign(offsets, offsets + n);
    c->settings = *s;
    return 0;
}
void gpiod_line_config_free(gpiod_line_config* c) { delete c; }

gpiod_request_config* gpiod_request_config_new(void) { return new gpiod_request_config{}; }
void gpiod_request_config_set_consumer(gpiod_request_config* c, const char* consumer) { c->consumer = consumer; }
void gpiod_request_config_free(gpiod_request_config* c) { delete c; }

gpiod_line_request* gpiod_chip_request_lines(gpiod_chip* chip, gpiod_request_config* req, gpiod_line_config* cfg) {
    if (cfg->offsets.size() != 1 || int(cfg->offsets[0]) >= chip->spec.lines) return errno = EINVAL, nullptr;
    if (cfg->settings.direction != GPIOD_LINE_DIRECTION_OUTPUT) return errno = EINVAL, nullptr;
    const unsigned int off = cfg->offsets[0];
    const int v = cfg->settings.value == GPIOD_LINE_VALUE_ACTIVE ? 1 : 0;
    if (!fake::fake_request_output(off, v, req->consumer)) return nullptr;
    return new gpiod_line_request{off};
}

int gpiod_line_request_set_value(gpiod_line_request* r, unsigned int offset, gpiod_line_value value) {
    if (offset != r->offset) return errno = EINVAL, -1;
    return fake::fake_set_value(offset, value == GPIOD_LINE_VALUE_ACTIVE ? 1 : 0) ? 0 : -1;
}

void gpiod_line_request_release(gpiod_line_request* r) {
    fake::fake_release(r->offset);
    delete r;
}

} // extern "C"
