// q3d/ports/linux/sys_io.hpp - the system calls the Linux transport makes, as a table of function
// pointers, so tests can replace the kernel with a fake (no hardware needed) and check the chunking
// and the error messages. real_sys() is the table that calls Linux.
//
// Conventions: every call returns >= 0 on success and -errno on failure (no global errno reads by the
// callers), so a fake states its failures explicitly.
#pragma once
#include <cstddef>
#include <cstdint>

namespace q3d::ports::linux_io {

struct sys_ops {
    void* user = nullptr;
    int (*open)(void* user, const char* path, int flags) = nullptr;       // fd, or -errno
    int (*close)(void* user, int fd) = nullptr;                           // 0, or -errno
    int (*ioctl)(void* user, int fd, unsigned long request, void* arg) = nullptr;  // >= 0, or -errno
    long (*read_text)(void* user, const char* path, char* buf, std::size_t cap) = nullptr;  // bytes, or -errno
    void (*sleep_ms)(void* user, std::uint32_t ms) = nullptr;
    int (*file_type)(void* user, const char* path) = nullptr;  // stat(2)'s S_IFMT bits, or -errno; optional
};

// The table that calls the kernel (open(2), close(2), ioctl(2), read(2), clock_nanosleep(2)).
[[nodiscard]] sys_ops real_sys();

// The GPIO lines the transport drives (DC, RESET, backlight), as a table of function pointers too:
// gpiod_lines (gpiod_lines.hpp) provides one from libgpiod, tests a fake.
enum class line : std::uint8_t { dc = 0, reset = 1, backlight = 2 };

struct gpio_ops {
    void* user = nullptr;
    int (*set)(void* user, line which, int value) = nullptr;  // 0, -errno, or -ENOENT when not wired
};

} // namespace q3d::ports::linux_io
