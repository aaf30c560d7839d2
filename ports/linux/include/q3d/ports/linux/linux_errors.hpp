// q3d/ports/linux/linux_errors.hpp - the messages the Linux transport gives for what users hit most:
// permissions (the spi and gpio groups), chip-select pins owned by the kernel, bufsiz, missing devices.
// Each writes one line (no trailing newline) into a caller buffer, truncating safely, and returns buf.
#pragma once
#include <cstddef>

namespace q3d::ports::linux_io {

// Opening a device node failed with errno `err`; `group` names who may open it ("spi", "gpio").
const char* format_open_error(char* buf, std::size_t cap, const char* path, int err, const char* group);
// Requesting GPIO `gpio` (BCM number / line offset) for `role` ("DC", "RESET", "backlight") failed.
const char* format_line_error(char* buf, std::size_t cap, const char* role, int gpio, int err);
// No gpiochip carries any of the comma-separated labels.
const char* format_chip_not_found(char* buf, std::size_t cap, const char* labels);
// An SPI message of `bytes` bytes failed; bufsiz for the EMSGSIZE explanation.
const char* format_transfer_error(char* buf, std::size_t cap, int err, std::size_t bytes, std::size_t bufsiz);
// Setting up the SPI mode or clock failed.
const char* format_setup_error(char* buf, std::size_t cap, const char* what, const char* path, int err);

// Whether `label` is one of the comma-separated `wanted` labels (exact match).
bool label_matches(const char* label, const char* wanted);

} // namespace q3d::ports::linux_io
