// ports/linux/src/sys_io.cpp - real_sys(): the kernel behind sys_ops.
#include "q3d/ports/linux/sys_io.hpp"

#include <cerrno>
#include <ctime>
#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace q3d::ports::linux_io {
namespace {

int sys_open(void*, const char* path, int flags) {
    const int fd = ::open(path, flags | O_CLOEXEC);
    return fd >= 0 ? fd : -errno;
}
int sys_close(void*, int fd) { return ::close(fd) == 0 ? 0 : -errno; }
int sys_ioctl(void*, int fd, unsigned long request, void* arg) {
    const int r = ::ioctl(fd, request, arg);
    return r >= 0 ? r : -errno;
}
long sys_read_text(void*, const char* path, char* buf, std::size_t cap) {
    const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return -errno;
    const ssize_t n = ::read(fd, buf, cap);
    const int e = errno;
    ::close(fd);
    return n >= 0 ? static_cast<long>(n) : -e;
}
int sys_file_type(void*, const char* path) {
    struct stat st {};
    return ::stat(path, &st) == 0 ? static_cast<int>(st.st_mode & S_IFMT) : -errno;
}
void sys_sleep_ms(void*, std::uint32_t ms) {
    timespec t{static_cast<time_t>(ms / 1000u), static_cast<long>(ms % 1000u) * 1000000L};
    while (::clock_nanosleep(CLOCK_MONOTONIC, 0, &t, &t) == EINTR) {
    }
}

} // namespace

sys_ops real_sys() {
    sys_ops s;
    s.open = sys_open;
    s.close = sys_close;
    s.ioctl = sys_ioctl;
    s.read_text = sys_read_text;
    s.sleep_ms = sys_sleep_ms;
    s.file_type = sys_file_type;
    return s;
}

} // namespace q3d::ports::linux_io
