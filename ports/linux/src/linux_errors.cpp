// ports/linux/src/linux_errors.cpp - see linux_errors.hpp.
#include "q3d/ports/linux/linux_errors.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace q3d::ports::linux_io {

const char* format_open_error(char* buf, std::size_t cap, const char* path, int err, const char* group) {
    if (err == EACCES || err == EPERM) {
        std::snprintf(buf, cap,
                      "cannot open %s: permission denied; add the user to the '%s' group "
                      "(sudo usermod -aG %s $USER, then log in again)",
                      path, group, group);
    } else if (err == ENOENT) {
        if (std::strcmp(group, "spi") == 0)
            std::snprintf(buf, cap, "%s does not exist: enable SPI (raspi-config, or dtparam=spi=on in config.txt)", path);
        else
            std::snprintf(buf, cap, "%s does not exist", path);
    } else if (err == EBUSY) {
        std::snprintf(buf, cap, "cannot open %s: device busy (another program has it open)", path);
    } else {
        std::snprintf(buf, cap, "cannot open %s: %s", path, std::strerror(err));
    }
    return buf;
}

const char* format_line_error(char* buf, std::size_t cap, const char* role, int gpio, int err) {
    if (err == EBUSY) {
        std::snprintf(buf, cap,
                      "GPIO %d (%s) is busy: the kernel owns it; chip-select pins CE0 (GPIO 8) and CE1 (GPIO 7) "
                      "belong to the SPI driver and cannot be requested; wire %s to another GPIO",
                      gpio, role, role);
    } else if (err == EACCES || err == EPERM) {
        std::snprintf(buf, cap,
                      "cannot request GPIO %d (%s): permission denied; add the user to the 'gpio' group "
                      "(sudo usermod -aG gpio $USER, then log in again)",
                      gpio, role);
    } else if (err == EINVAL) {
        std::snprintf(buf, cap, "GPIO %d (%s) does not exist on this gpiochip", gpio, role);
    } else {
        std::snprintf(buf, cap, "cannot request GPIO %d (%s): %s", gpio, role, std::strerror(err));
    }
    return buf;
}

const char* format_chip_not_found(char* buf, std::size_t cap, const char* labels) {
    std::snprintf(buf, cap,
                  "no gpiochip labelled %s (gpiochip numbers change between kernels: q3d finds the chip by "
                  "label; list them with gpiodetect)",
                  labels);
    return buf;
}

const char* format_transfer_error(char* buf, std::size_t cap, int err, std::size_t bytes, std::size_t bufsiz) {
    if (err == EMSGSIZE) {
        std::snprintf(buf, cap,
                      "SPI message of %zu bytes rejected (EMSGSIZE): larger than spidev's bufsiz %zu "
                      "(/sys/module/spidev/parameters/bufsiz)",
                      bytes, bufsiz);
    } else {
        std::snprintf(buf, cap, "SPI transfer of %zu bytes failed: %s", bytes, std::strerror(err));
    }
    return buf;
}

const char* format_setup_error(char* buf, std::size_t cap, const char* what, const char* path, int err) {
    std::snprintf(buf, cap, "cannot set %s on %s: %s", what, path, std::strerror(err));
    return buf;
}

bool label_matches(const char* label, const char* wanted) {
    if (label == nullptr || wanted == nullptr) return false;
    const std::size_t n = std::strlen(label);
    for (const char* p = wanted; *p != '\0';) {
        const char* end = std::strchr(p, ',');
        const std::size_t len = end != nullptr ? static_cast<std::size_t>(end - p) : std::strlen(p);
        if (len == n && std::strncmp(p, label, n) == 0) return true;
        if (end == nullptr) break;
        p = end + 1;
    }
    return false;
}

} // namespace q3d::ports::linux_io
