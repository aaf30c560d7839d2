// The Linux spidev transport against a fake kernel: bufsiz and the 511-transfer limit respected,
// commands at <= 10 MHz and pixels at full speed, DC toggled around commands, clear error messages.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <string>
#include <sys/stat.h>
#include <utility>
#include <vector>

#include "q3d/ports/driver.hpp"
#include "q3d/ports/linux/linux_errors.hpp"
#include "q3d/ports/linux/spidev_bus.hpp"
#include "q3d/ports/linux/transfer_plan.hpp"
#include "q3d/ports/panels.hpp"

namespace {

using namespace q3d::ports::linux_io;

struct message {
    std::vector<std::uint32_t> lens;
    std::uint32_t hz = 0;
    int dc = -1;
};

struct fake_kernel {
    std::string bufsiz_text = "4096\n";
    int open_error = 0;          // errno to fail open with
    int fail_message_errno = 0;  // errno for the next SPI message
    std::uint32_t mode_hz = 0;
    int dc = -1;
    std::vector<message> messages;
    std::string gpio_trace;
};

fake_kernel* K(void* u) { return static_cast<fake_kernel*>(u); }

sys_ops fake_sys(fake_kernel& k) {
    sys_ops s;
    s.user = &k;
    s.open = [](void* u, const char*, int) { return K(u)->open_error != 0 ? -K(u)->open_error : 7; };
    s.close = [](void*, int) { return 0; };
    s.ioctl = [](void* u, int fd, unsigned long req, void* arg) -> int {
        if (fd != 7) return -EBADF;
        if (req == SPI_IOC_WR_MAX_SPEED_HZ) K(u)->mode_hz = *static_cast<std::uint32_t*>(arg);
        if (_IOC_TYPE(req) != SPI_IOC_MAGIC || _IOC_NR(req) != 0) return 0;  // mode / bits / speed
        if (K(u)->fail_message_errno != 0) return -K(u)->fail_message_errno;
        const std::size_t n = _IOC_SIZE(req) / sizeof(spi_ioc_transfer);
        const auto* t = static_cast<const spi_ioc_transfer*>(arg);
        message m;
        m.hz = t[0].speed_hz;
        m.dc = K(u)->dc;
        for (std::size_t i = 0; i < n; ++i) {
            m.lens.push_back(t[i].len);
            EXPECT_EQ(t[i].speed_hz, m.hz);
            EXPECT_EQ(t[i].bits_per_word, 8);
            EXPECT_NE(t[i].tx_buf, 0u);
            EXPECT_EQ(t[i].rx_buf, 0u);
        }
        K(u)->messages.push_back(m);
        return 0;
    };
    s.read_text = [](void* u, const char* path, char* buf, std::size_t cap) -> long {
        if (std::strcmp(path, bufsiz_path) != 0) return -ENOENT;
        const std::string& t = K(u)->bufsiz_text;
        if (t.empty()) return -ENOENT;
        const std::size_t n = t.size() < cap ? t.size() : cap;
        std::memcpy(buf, t.data(), n);
        return static_cast<long>(n);
    };
    s.sleep_ms = [](void*, std::uint32_t) {};
    return s;
}

gpio_ops fake_gpio(fake_kernel& k) {
    gpio_ops g;
    g.user = &k;
    g.set = [](void* u, line which, int v) {
        if (which == line::dc) K(u)->dc = v;
        K(u)->gpio_trace += (which == line::dc ? "D" : which == line::reset ? "R" : "B") + std::to_string(v);
        return 0;
    };
    return g;
}

TEST(LinuxPlan, ChunksRespectBufsizAlignmentAndTransferCount) {
    std::mt19937 rng(12345);
    for (int iter = 0; iter < 2000; ++iter) {
        transfer_limits lim;
        lim.bufsiz = std::uniform_int_distribution<std::size_t>(1, 70000)(rng);
        lim.max_transfer = std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? std::uniform_int_distribution<std::size_t>(1, 300)(rng) : 0;
        lim.max_transfers = std::uniform_int_distribution<std::size_t>(1, 2000)(rng);
        std::size_t n = std::uniform_int_distribution<std::size_t>(1, 400000)(rng);
        const std::size_t chunk = transfer_chunk(lim);
        std::size_t sent = 0, total = n;
        while (n > 0) {
            const message_plan p = plan_message(n, lim);
            ASSERT_GT(p.bytes, 0u);
            ASSERT_LE(p.bytes, n);
            ASSERT_LE(p.transfers, max_transfers_per_message);
            ASSERT_LE(p.transfers, lim.max_transfers);
            ASSERT_EQ(p.transfers, (p.bytes + chunk - 1) / chunk);
            if (lim.bufsiz >= dma_align) {
                ASSERT_LE(p.bytes, lim.bufsiz);
            }
            n -= p.bytes;
            sent += p.bytes;
        }
        ASSERT_EQ(sent, total);
    }
}

TEST(LinuxPlan, KnownCases) {
    EXPECT_EQ(transfer_chunk({4096, 0, 511}), 4096u);
    EXPECT_EQ(transfer_chunk({65535, 0, 511}), 65408u);  // kept DMA-aligned: 65535 would round up past bufsiz
    EXPECT_EQ(count_messages(115200, {4096, 0, 511}), 29u);  // a 240x240 RGB565 frame
    EXPECT_EQ(count_messages(115200, {65536, 0, 511}), 2u);
    const message_plan p = plan_message(100000, {65536, 64, 2000});
    EXPECT_EQ(p.transfers, 511u);  // SPI_IOC_MESSAGE(N) breaks at N >= 512
    EXPECT_EQ(p.bytes, 511u * 64u);
    EXPECT_EQ(parse_bufsiz("65536\n", 6), 65536u);
    EXPECT_EQ(parse_bufsiz("junk", 4), default_bufsiz);
    EXPECT_EQ(parse_bufsiz("0", 1), default_bufsiz);
}

TEST(LinuxSpidev, CommandsSlowPixelsFastDcAroundCommands) {
    fake_kernel k;
    spidev_bus bus(fake_sys(k), fake_gpio(k));
    ASSERT_EQ(bus.open({}), q3d::status::ok) << bus.error();
    EXPECT_EQ(k.mode_hz, 62'500'000u);
    const std::uint8_t params[4] = {0, 0, 0, 239};
    ASSERT_EQ(bus.command(0x2A, params, 4), q3d::status::ok);
    std::vector<std::uint8_t> px(10000);
    ASSERT_EQ(bus.pixels(px.data(), px.size()), q3d::status::ok);
    ASSERT_EQ(k.messages.size(), 5u);
    EXPECT_EQ(k.messages[0].dc, 0);
    EXPECT_EQ(k.messages[0].lens, std::vector<std::uint32_t>{1});
    EXPECT_EQ(k.messages[0].hz, 10'000'000u);
    EXPECT_EQ(k.messages[1].dc, 1);
    EXPECT_EQ(k.messages[1].lens, std::vector<std::uint32_t>{4});
    EXPECT_EQ(k.messages[1].hz, 10'000'000u);
    for (int i = 2; i < 5; ++i) {
        EXPECT_EQ(k.messages[i].hz, 62'500'000u);
        EXPECT_EQ(k.messages[i].dc, 1);
    }
    EXPECT_EQ(k.messages[2].lens, std::vector<std::uint32_t>{4096});
    EXPECT_EQ(k.messages[4].lens, std::vector<std::uint32_t>{10000 - 8192});
    EXPECT_EQ(k.gpio_trace, "D0D1");  // DC stays high for the pixels: no redundant GPIO calls
}

TEST(LinuxSpidev, BufsizFromSysfsAndPerTransferLimit) {
    fake_kernel k;
    k.bufsiz_text = "65536\n";
    spidev_config cfg;
    cfg.max_transfer = 1000;
    spidev_bus bus(fake_sys(k), fake_gpio(k));
    ASSERT_EQ(bus.open(cfg), q3d::status::ok);
    EXPECT_EQ(bus.bufsiz(), 65536u);
    std::vector<std::uint8_t> px(115200);
    ASSERT_EQ(bus.pixels(px.data(), px.size()), q3d::status::ok);
    std::size_t total = 0;
    for (const message& m : k.messages) {
        EXPECT_LE(m.lens.size(), spidev_bus::transfer_slots);
        std::size_t bytes = 0;
        for (std::uint32_t l : m.lens) {
            EXPECT_LE(l, 1000u);
            bytes += l;
        }
        EXPECT_LE(bytes, 65536u);
        total += bytes;
    }
    EXPECT_EQ(total, 115200u);
}

TEST(LinuxSpidev, DriverInitOverTheFakeKernel) {
    fake_kernel k;
    k.bufsiz_text = "";  // no sysfs file: the 4096 default
    spidev_bus bus(fake_sys(k), fake_gpio(k));
    ASSERT_EQ(bus.open({}), q3d::status::ok);
    EXPECT_EQ(bus.bufsiz(), 4096u);
    q3d::ports::panel_driver<spidev_bus> drv(bus, q3d::ports::st7789::panel_240x240);
    ASSERT_EQ(drv.init(), q3d::status::ok);
    EXPECT_EQ(k.gpio_trace.rfind("R0R1D0", 0), 0u) << k.gpio_trace;
    for (const message& m : k.messages) EXPECT_EQ(m.hz, 10'000'000u);  // init is all commands
}

TEST(LinuxSpidev, ErrorMessagesExplainTheUsualCauses) {
    fake_kernel k;
    k.open_error = EACCES;
    spidev_bus bus(fake_sys(k), fake_gpio(k));
    EXPECT_EQ(bus.open({}), q3d::status::bus_error);
    EXPECT_NE(std::string(bus.error()).find("'spi' group"), std::string::npos) << bus.error();
    k.open_error = ENOENT;
    EXPECT_EQ(bus.open({}), q3d::status::bus_error);
    EXPECT_NE(std::string(bus.error()).find("enable SPI"), std::string::npos) << bus.error();
    k.open_error = 0;
    ASSERT_EQ(bus.open({}), q3d::status::ok);
    k.fail_message_errno = EMSGSIZE;
    std::uint8_t px[16] = {};
    EXPECT_EQ(bus.pixels(px, 16), q3d::status::bus_error);
    EXPECT_NE(std::string(bus.error()).find("bufsiz 4096"), std::string::npos) << bus.error();

    char buf[256];
    EXPECT_NE(std::string(format_line_error(buf, sizeof buf, "DC", 8, EBUSY)).find("CE0 (GPIO 8)"), std::string::npos);
    EXPECT_NE(std::string(format_line_error(buf, sizeof buf, "RESET", 27, EACCES)).find("'gpio' group"), std::string::npos);
    EXPECT_NE(std::string(format_open_error(buf, sizeof buf, "/dev/gpiochip0", EPERM, "gpio")).find("'gpio' group"),
              std::string::npos);
    EXPECT_NE(std::string(format_chip_not_found(buf, sizeof buf, "pinctrl-rp1")).find("by label"), std::string::npos);
    char tiny[8];
    format_line_error(tiny, sizeof tiny, "DC", 8, EBUSY);  // truncates safely
    EXPECT_EQ(std::strlen(tiny), 7u);
}

TEST(LinuxSpidev, ChipLabelsMatchExactly) {
    const char* wanted = "pinctrl-rp1,pinctrl-bcm2711,pinctrl-bcm2835";
    EXPECT_TRUE(label_matches("pinctrl-rp1", wanted));
    EXPECT_TRUE(label_matches("pinctrl-bcm2835", wanted));
    EXPECT_FALSE(label_matches("pinctrl-bcm", wanted));
    EXPECT_FALSE(label_matches("gpio-mockup-A", wanted));
    EXPECT_FALSE(label_matches(nullptr, wanted));
}

TEST(LinuxSpidev, NotOpenIsAnErrorNotACrash) {
    fake_kernel k;
    spidev_bus bus(fake_sys(k), fake_gpio(k));
    std::uint8_t b = 0;
    EXPECT_EQ(bus.pixels(&b, 1), q3d::status::bus_error);
    gpio_ops none;
    spidev_bus nogpio(fake_sys(k), none);
    ASSERT_EQ(nogpio.open({}), q3d::status::ok);
    EXPECT_EQ(nogpio.command(0x29, nullptr, 0), q3d::status::bus_error);  // DC is required
    EXPECT_EQ(nogpio.set_reset(true), q3d::status::unsupported);
}

TEST(LinuxSpidev, NotAnSpiDeviceSaysWhatItIs) {
    fake_kernel k;
    sys_ops sys = fake_sys(k);
    static int kind = 0;
    sys.file_type = [](void*, const char*) { return kind; };
    for (const auto& [type, word] : {std::pair{S_IFREG, "a regular file"}, {S_IFIFO, "a FIFO"}, {S_IFDIR, "a directory"}}) {
        kind = type;
        spidev_bus bus(sys, fake_gpio(k));
        EXPECT_EQ(bus.open({}), q3d::status::bus_error);
        EXPECT_NE(std::string(bus.error()).find(std::string("is not an SPI device: it is ") + word), std::string::npos)
            << bus.error();
    }
    // A character device that is not spidev (/dev/null, a tty) refuses SPI_IOC_WR_MODE with ENOTTY.
    kind = S_IFCHR;
    sys.ioctl = [](void*, int, unsigned long, void*) { return -ENOTTY; };
    spidev_bus bus(sys, fake_gpio(k));
    EXPECT_EQ(bus.open({}), q3d::status::bus_error);
    EXPECT_NE(std::string(bus.error()).find("is not an SPI device: it refuses the SPI ioctls"), std::string::npos)
        << bus.error();
}

TEST(LinuxSpidev, MissingDevicesNameTheRealCause) {
    char buf[256];
    EXPECT_NE(std::string(format_open_error(buf, sizeof buf, "", ENOENT, "spi")).find("no device path given"),
              std::string::npos);
    const std::string typo = format_open_error(buf, sizeof buf, "/dve/spidev0.0", ENOENT, "spi");
    EXPECT_NE(typo.find("there is no directory /dve"), std::string::npos) << typo;
    EXPECT_EQ(typo.find("enable SPI"), std::string::npos) << typo;
    const std::string off = format_open_error(buf, sizeof buf, "/dev/spidev0.0", ENOENT, "spi");
    EXPECT_NE(off.find("dtparam=spi=on in /boot/firmware/config.txt"), std::string::npos) << off;
}

TEST(LinuxSpidev, DcNotWiredIsExplained) {
    fake_kernel k;
    gpio_ops no_dc;
    no_dc.set = [](void*, line which, int) { return which == line::dc ? -ENOENT : 0; };
    spidev_bus bus(fake_sys(k), no_dc);
    ASSERT_EQ(bus.open({}), q3d::status::ok);
    EXPECT_EQ(bus.command(0x29, nullptr, 0), q3d::status::bus_error);
    EXPECT_NE(std::string(bus.error()).find("DC line is not wired"), std::string::npos) << bus.error();
    spidev_bus none(fake_sys(k), gpio_ops{});
    ASSERT_EQ(none.open({}), q3d::status::ok);
    EXPECT_EQ(none.pixels(reinterpret_cast<const std::uint8_t*>("ab"), 2), q3d::status::bus_error);
    EXPECT_NE(std::string(none.error()).find("DC line is not wired"), std::string::npos) << none.error();
}

} // namespace
