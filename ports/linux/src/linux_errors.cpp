// ports/linux/src/linux_errors.cpp - see linux_errors.hpp.
#include "q3d/ports/linux/linux_errors.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>

namespace q3d::ports::linux_io {

// ENOENT: an empty path, a directory that does not exist (a typo), or a missing spidev node (SPI off).
static void format_missing(char* buf, std::size_t cap, const char* path, const char* group) {
    if (path[0] == '\0') {
        std::snprintf(buf, cap, "no device path given (q3d-pi --spi /dev/spidev0.0)");
        return;
    }
    const char* slash = std::strrchr(path, '/');
    char dir[128] = "/";
    if (slash != nullptr && slash != path) {
        const std::size_t n = static_cast<std::size_t>(slash - path) < sizeof dir - 1 ? static_cast<std::size_t>(slash - path) : sizeof dir - 1;
        std::memcpy(dir, path, n);
        dir[n] = '\0';
    }
    struct stat st {};
    if (slash != nullptr && (::stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))) {
        std::snprintf(buf, cap, "%s does not exist: there is no directory %s (a typo? SPI devices are /dev/spidevB.C)", path, dir);
    } else if (std::strcmp(group, "spi") == 0 && std::strncmp(path, "/dev/spidev", 11) == 0) {
        std::snprintf(buf, cap,
                      "%s does not exist: enable SPI (sudo raspi-config nonint do_spi 0, or dtparam=spi=on in "
                      "/boot/firmware/config.txt, /boot/config.txt on older systems; then reboot)",
                      path);
    } else {
        std::snprintf(buf, cap, "%s does not exist", path);
    }
}

const char* format_open_error(char* buf, std::size_t cap, const char* path, int err, const char* group) {
    if (err == EACCES || err == EPERM) {
        std::snprintf(buf, cap,
                      "cannot open %s: permission denied; add the user to the '%s' group "
                      "(sudo usermod -aG %s $USER, then log in again)",
                      path, group, group);
    } else if (err == ENOENT) {
        format_missing(buf, cap, path, group);
    } else if (err == EBUSY) {
        std::snprintf(buf, cap, "cannot open %s: device busy (another program has it open)", path);
    } else {
        std::snprintf(buf, cap, "cannot open %s: %s", path, std::strerror(err));
    }
    return buf;
}

const char* format_not_spi(char* buf, std::size_t cap, const char* path, const char* kind, int err) {
    if (kind != nullptr)
        std::snprintf(buf, cap, "%s is not an SPI device: it is %s (SPI devices are /dev/spidevB.C)", path, kind);
    else
        std::snprintf(buf, cap, "%s is not an SPI device: it refuses the SPI ioctls (%s); SPI devices are /dev/spidevB.C",
                      path, std::strerror(err));
    return buf;
}

const char* format_line_error(char* buf, std::size_t cap, const char* role, int gpio, int err, const char* holder) {
    if (err == EBUSY) {
        const bool named = holder != nullptr && holder[0] != '\0';
        std::snprintf(buf, cap,
                      "GPIO %d (%s) is busy: held by %s%s%s; chip-select pins CE0 (GPIO 8) and CE1 (GPIO 7) "
                      "belong to the SPI driver and cannot be requested; stop the holder or wire %s to another GPIO",
                      gpio, role, named ? "'" : "", named ? holder : "another consumer (gpioinfo shows it)",
                      named ? "'" : "", role);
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

const char* format_chip_not_found(char* buf, std::size_t cap, const char* labels, const char* found) {
    if (found == nullptr || found[0] == '\0')
        std::snprintf(buf, cap,
                      "no gpiochip labelled %s (q3d finds the chip by label), and no /dev/gpiochip* at all (not a "
                      "Raspberry Pi? q3d-pi --dry-run runs without one)",
                      labels);
    else
        std::snprintf(buf, cap,
                      "no gpiochip labelled %s; found %s (q3d finds the chip by label since gpiochip numbers change "
                      "between kernels: pass --chip NAME|LABEL|PATH)",
                      labels, found);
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
