// ports/linux/src/threaded_bus.cpp - see threaded_bus.hpp.
#include "q3d/ports/linux/threaded_bus.hpp"

#include <chrono>

namespace q3d::ports::linux_io {
namespace {
std::uint64_t now_ns() {
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count());
}
} // namespace

threaded_bus::threaded_bus(bus_interface& inner) : inner_(inner), worker_([this] { run(); }) {}

threaded_bus::~threaded_bus() {
    {
        std::unique_lock<std::mutex> lock(m_);
        (void)idle(lock);
        stop_ = true;
    }
    cv_.notify_all();
    worker_.join();
}

void threaded_bus::run() {
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
        cv_.wait(lock, [this] { return stop_ || job_ != nullptr; });
        if (job_ == nullptr) return;  // stop_ with nothing left to send
        const std::uint8_t* bytes = job_;
        const std::size_t n = len_;
        lock.unlock();
        const std::uint64_t t0 = now_ns();
        const status s = inner_.pixels(bytes, n);
        const std::uint64_t spent = now_ns() - t0;
        lock.lock();
        sending_ns_ += spent;
        if (s != status::ok && failed_ == status::ok) failed_ = s;
        job_ = nullptr;
        busy_ = false;
        cv_.notify_all();
    }
}

status threaded_bus::idle(std::unique_lock<std::mutex>& lock) {
    if (busy_) {
        const std::uint64_t t0 = now_ns();
        cv_.wait(lock, [this] { return !busy_; });
        waited_ns_ += now_ns() - t0;
    }
    return failed_;
}

status threaded_bus::start_pixels(const std::uint8_t* bytes, std::size_t n) {
    if (n != 0 && bytes == nullptr) return status::bad_argument;
    std::unique_lock<std::mutex> lock(m_);
    const status before = idle(lock);  // one transfer in flight at most
    if (before != status::ok || n == 0) return before;
    job_ = bytes;
    len_ = n;
    busy_ = true;
    ++started_;
    cv_.notify_all();
    return status::ok;
}

status threaded_bus::wait() {
    std::unique_lock<std::mutex> lock(m_);
    const status s = idle(lock);
    failed_ = status::ok;
    return s;
}

status threaded_bus::command(std::uint8_t cmd, const std::uint8_t* params, std::size_t n) {
    std::unique_lock<std::mutex> lock(m_);
    const status s = idle(lock);
    return s != status::ok ? s : inner_.command(cmd, params, n);
}

status threaded_bus::pixels(const std::uint8_t* bytes, std::size_t n) {
    std::unique_lock<std::mutex> lock(m_);
    const status s = idle(lock);
    return s != status::ok ? s : inner_.pixels(bytes, n);
}

status threaded_bus::set_reset(bool asserted) {
    std::unique_lock<std::mutex> lock(m_);
    const status s = idle(lock);
    return s != status::ok ? s : inner_.set_reset(asserted);
}

status threaded_bus::set_backlight(std::uint8_t level) {
    std::unique_lock<std::mutex> lock(m_);
    const status s = idle(lock);
    return s != status::ok ? s : inner_.set_backlight(level);
}

void threaded_bus::delay_ms(std::uint32_t ms) {
    std::unique_lock<std::mutex> lock(m_);
    (void)idle(lock);
    lock.unlock();
    inner_.delay_ms(ms);
}

std::uint64_t threaded_bus::sending_ns() const {
    std::lock_guard<std::mutex> lock(m_);
    return sending_ns_;
}

} // namespace q3d::ports::linux_io
