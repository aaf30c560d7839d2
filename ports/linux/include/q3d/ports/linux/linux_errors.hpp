// q3d/ports/linux/linux_errors.hpp - the messages the Linux transport gives for what users hit most:
// permissions (the spi and gpio groups), chip-select pins owned by the kernel, bufsiz, missing devices.
// Each writes one line (no trailing newline) into a caller buffer, truncating safely, and returns buf.
#pragma once
#include <cstddef>

namespace q3d::ports::linux_io {

// Opening a device node failed with errno `err`; `group` names who may open it ("spi", "gpio").
const char* format_open_error(char* buf, std::size_t cap, const char* path, int err, const char* group);
// Requesting GPIO `gpio` (BCM number / line offset) for `role` ("DC", "RESET", "backlight") failed;
// `holder` is the consumer that holds a busy line ("" or null when unknown).
const char* format_line_error(char* buf, std::size_t cap, const char* role, int gpio, int err,
                              const char* holder = nullptr);
// No gpiochip carries any of the comma-separated labels; `found` lists the chips there are
// ("gpiochip0 (pinctrl-bcm2711), ..."; "" when there is none).
const char* format_chip_not_found(char* buf, std::size_t cap, const char* labels, const char* found = "");
// The device opened but is not an SPI device: `kind` says what it is ("a regular file", "a FIFO", ...,
// or null for a character device that refused the SPI ioctls with `err`).
const char* format_not_spi(char* buf, std::size_t cap, const char* path, const char* kind, int err);
// An SPI message of `bytes` bytes failed; bufsiz for the EMSGSIZE explanation.
const char* format_transfer_error(char* buf, std::size_t cap, int err, std::size_t bytes, std::size_t bufsiz);
// Setting up the SPI mode or clock failed.
const char* format_setup_error(char* buf, std::size_t cap, const char* what, const char* path, int err);

// Whether `label` is one of the comma-separated `wanted` labels (exact match).
bool label_matches(const char* label, const char* wanted);

} // namespace q3d::ports::linux_io
