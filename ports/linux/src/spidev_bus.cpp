// ports/linux/src/spidev_bus.cpp - see spidev_bus.hpp.
#include "q3d/ports/linux/spidev_bus.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>

#include "q3d/ports/linux/linux_errors.hpp"

namespace q3d::ports::linux_io {

namespace {
constexpr const char* dc_missing =
    "the DC line is not wired (--dc -1 or no GPIO lines given): 4-wire SPI panels tell commands from pixels "
    "by DC; wire it to a GPIO and pass its BCM number (--dc 25)";
} // namespace

status spidev_bus::open(const spidev_config& cfg) {
    close();
    cfg_ = cfg;
    err_[0] = '\0';
    char text[32] = {};
    const long got = sys_.read_text(sys_.user, bufsiz_path, text, sizeof text - 1);
    limits_.bufsiz = got > 0 ? parse_bufsiz(text, static_cast<std::size_t>(got)) : default_bufsiz;
    limits_.max_transfer = cfg.max_transfer;
    limits_.max_transfers = transfer_slots;

    const int fd = sys_.open(sys_.user, cfg.device, O_RDWR);
    if (fd < 0) {
        format_open_error(err_, sizeof err_, cfg.device, -fd, "spi");
        return status::bus_error;
    }
    fd_ = fd;
    if (const char* kind = not_a_device(cfg.device)) {
        format_not_spi(err_, sizeof err_, cfg.device, kind, 0);
        close();
        return status::bus_error;
    }
    std::uint8_t mode = cfg.mode, bits = 8;
    std::uint32_t hz = cfg.pixel_hz;
    int r = sys_.ioctl(sys_.user, fd_, SPI_IOC_WR_MODE, &mode);
    if (r == -ENOTTY || r == -EINVAL) {
        format_not_spi(err_, sizeof err_, cfg.device, nullptr, -r);  // /dev/null, a tty, ...
    } else if (r < 0) {
        format_setup_error(err_, sizeof err_, "SPI mode", cfg.device, -r);
    } else if ((r = sys_.ioctl(sys_.user, fd_, SPI_IOC_WR_BITS_PER_WORD, &bits)) < 0) {
        format_setup_error(err_, sizeof err_, "8 bits per word", cfg.device, -r);
    } else if ((r = sys_.ioctl(sys_.user, fd_, SPI_IOC_WR_MAX_SPEED_HZ, &hz)) < 0) {
        format_setup_error(err_, sizeof err_, "the SPI clock", cfg.device, -r);
    }
    if (r < 0) {
        close();
        return status::bus_error;
    }
    return status::ok;
}

// What the path is when it is not a character device (a regular file, a FIFO, ...); null otherwise or
// when the sys table cannot tell.
const char* spidev_bus::not_a_device(const char* path) const {
    if (sys_.file_type == nullptr) return nullptr;
    const int t = sys_.file_type(sys_.user, path);
    if (t < 0 || t == S_IFCHR) return nullptr;
    if (t == S_IFREG) return "a regular file";
    if (t == S_IFIFO) return "a FIFO";
    if (t == S_IFDIR) return "a directory";
    if (t == S_IFSOCK) return "a socket";
    if (t == S_IFBLK) return "a block device";
    return "not a character device";
}

void spidev_bus::close() {
    if (fd_ >= 0) sys_.close(sys_.user, fd_);
    fd_ = -1;
    dc_level_ = -1;
}

status spidev_bus::set_line(line which, int value, const char* role) {
    if (gpio_.set == nullptr) {
        if (which == line::dc) std::snprintf(err_, sizeof err_, "%s", dc_missing);
        return status::unsupported;
    }
    if (which == line::dc && value == dc_level_) return status::ok;  // skip the syscall: DC is where we left it
    const int r = gpio_.set(gpio_.user, which, value);
    if (which == line::dc) dc_level_ = r == 0 ? value : -1;
    if (r == -ENOENT) {
        if (which == line::dc) std::snprintf(err_, sizeof err_, "%s", dc_missing);
        return status::unsupported;
    }
    if (r < 0) {
        std::snprintf(err_, sizeof err_, "cannot set the %s line: %s", role, std::strerror(-r));
        return status::bus_error;
    }
    return status::ok;
}

status spidev_bus::stream(const std::uint8_t* bytes, std::size_t n, std::uint32_t hz) {
    if (fd_ < 0) {
        std::snprintf(err_, sizeof err_, "the SPI device is not open");
        return status::bus_error;
    }
    const std::size_t chunk = transfer_chunk(limits_);
    while (n > 0) {
        const message_plan p = plan_message(n, limits_);
        std::size_t left = p.bytes;
        for (std::size_t i = 0; i < p.transfers; ++i) {
            const std::size_t len = left < chunk ? left : chunk;
            spi_ioc_transfer& t = xfers_[i];
            t = spi_ioc_transfer{};
            t.tx_buf = reinterpret_cast<std::uintptr_t>(bytes);
            t.len = static_cast<std::uint32_t>(len);
            t.speed_hz = hz;
            t.bits_per_word = 8;
            bytes += len;
            left -= len;
        }
        const int r = sys_.ioctl(sys_.user, fd_, SPI_IOC_MESSAGE(p.transfers), xfers_);
        if (r < 0) {
            format_transfer_error(err_, sizeof err_, -r, p.bytes, limits_.bufsiz);
            return status::bus_error;
        }
        ++messages_;
        n -= p.bytes;
    }
    return status::ok;
}

status spidev_bus::command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n) {
    if (n != 0 && params == nullptr) return status::bad_argument;
    const std::uint32_t hz = cfg_.command_hz < cfg_.pixel_hz ? cfg_.command_hz : cfg_.pixel_hz;
    status s = set_line(line::dc, 0, "DC");
    if (s != status::ok) return s == status::unsupported ? status::bus_error : s;  // DC is required
    if ((s = stream(&cmd, 1, hz)) != status::ok) return s;
    if ((s = set_line(line::dc, 1, "DC")) != status::ok) return s;
    return n != 0 ? stream(params, n, hz) : status::ok;
}

status spidev_bus::pixels(const std::uint8_t* bytes, std::size_t n) {
    if (n != 0 && bytes == nullptr) return status::bad_argument;
    if (n == 0) return status::ok;
    // DC was left high by the last command's parameters (or set here if a caller streams first).
    const status s = set_line(line::dc, 1, "DC");
    if (s != status::ok) return s == status::unsupported ? status::bus_error : s;
    return stream(bytes, n, cfg_.pixel_hz);
}

status spidev_bus::set_reset(bool asserted) { return set_line(line::reset, asserted ? 0 : 1, "RESET"); }

status spidev_bus::set_backlight(std::uint8_t level) { return set_line(line::backlight, level != 0 ? 1 : 0, "backlight"); }

void spidev_bus::delay_ms(std::uint32_t ms) {
    if (sys_.sleep_ms != nullptr) sys_.sleep_ms(sys_.user, ms);
}

} // namespace q3d::ports::linux_io
