// q3d/status.hpp - the one error type of the library.
//
// Library functions that can fail return a [[nodiscard]] status; they never abort, throw or write
// out of bounds on bad input. `ok` is zero so `if (s != status::ok)` and `if (!is_ok(s))` both read well.
#pragma once
#include <cstdint>

namespace q3d {

enum class status : std::uint8_t {
    ok = 0,
    bad_argument,        // a null pointer, a negative size, an index out of range, ...
    viewport_too_large,  // the viewport exceeds what the subpixel setting's arithmetic supports
    buffer_too_small,    // a caller-owned buffer is smaller than the operation needs (a depth buffer
                         // short of the pixels a draw may write, a scene's memory or band bins)
    unsupported,         // a valid request this build or device does not support
    bus_error,           // a transport reported a failure
    timeout,             // a device did not answer in time
};

[[nodiscard]] constexpr bool is_ok(status s) { return s == status::ok; }

// A short, static, human-readable name (for logs and the host tools).
[[nodiscard]] constexpr const char* to_string(status s) {
    switch (s) {
    case status::ok: return "ok";
    case status::bad_argument: return "bad argument";
    case status::viewport_too_large: return "viewport too large for the subpixel setting";
    case status::buffer_too_small: return "buffer too small";
    case status::unsupported: return "unsupported";
    case status::bus_error: return "bus error";
    case status::timeout: return "timeout";
    }
    return "unknown status";
}

} // namespace q3d
