// Perspective and orthographic projection matrices (see q3d/geometry/projection.hpp).
#include "q3d/geometry/projection.hpp"

#include <cstdint>

#include "q3d/geometry/wide.hpp"

namespace q3d {

namespace {

constexpr int trig_bits = 30;
constexpr std::int64_t trig_one = std::int64_t(1) << trig_bits;
constexpr std::int64_t pi_q30 = 3373259426;  // round(pi * 2^30)

// round(a * b / 2^30) for 2.30 operands.
constexpr std::int64_t mul30(std::int64_t a, std::int64_t b) { return detail::shr_round(a * b, trig_bits); }

// 1 - x2/(k0 k1) (1 - x2/(k2 k3) (...)): the Horner form shared by cos and sin/t. x2 = t^2 in 2.30.
constexpr std::int64_t taylor(std::int64_t x2, const int* denominators, int n) {
    std::int64_t acc = trig_one;
    for (int i = n - 1; i >= 0; --i) acc = trig_one - round_half_up_div(mul30(x2, acc), denominators[i]);
    return acc;
}

// t in [0, pi/2]: the first omitted terms are below 2^-33.
constexpr std::int64_t cos_q30(std::int64_t t) {
    constexpr int d[] = {2, 12, 30, 56, 90, 132, 182, 240};  // (2k-1)(2k)
    return taylor(mul30(t, t), d, 8);
}
constexpr std::int64_t sinc_q30(std::int64_t t) {  // sin(t) / t
    constexpr int d[] = {6, 20, 42, 72, 110, 156, 210, 272};  // (2k)(2k+1)
    return taylor(mul30(t, t), d, 8);
}

bool fits(std::int64_t raw) { return raw >= INT32_MIN && raw <= INT32_MAX; }

} // namespace

status focal_length(binary_angle fov_y, q16_16& out) {
    if (fov_y == 0 || fov_y >= 32768) return status::bad_argument;
    // Half angle t = fov_y * 2 pi / 65536 / 2 = fov_y * pi / 65536, in 2.30.
    const std::int64_t t = round_half_up_div(std::int64_t(fov_y) * pi_q30, 65536);
    // cot t = cos t / (t * sinc t) = (cos/sinc) * 2^32 / (2^32 t): keep cos/sinc at 32 fraction bits
    // (< 2^33), then divide by fov_y * pi exactly: 2^32 t = fov_y * pi * 2^16 -> result in q16_16.
    const std::int64_t ratio = round_half_up_div(cos_q30(t) * (std::int64_t(1) << 32), sinc_q30(t));
    const std::int64_t f = round_half_up_div(ratio * (std::int64_t(1) << 30), std::int64_t(fov_y) * pi_q30);
    if (!fits(f)) return status::bad_argument;
    out = q16_16::from_raw(static_cast<std::int32_t>(f));
    return status::ok;
}

status perspective(binary_angle fov_y, q16_16 aspect, q16_16 near_plane, q16_16 far_plane, mat4& out) {
    if (aspect.raw() <= 0 || near_plane.raw() <= 0 || far_plane.raw() <= near_plane.raw()) return status::bad_argument;
    q16_16 f{};
    if (focal_length(fov_y, f) != status::ok) return status::bad_argument;
    const std::int64_t n = near_plane.raw(), fa = far_plane.raw(), depth = fa - n;
    const std::int64_t m00 = round_half_up_div(std::int64_t(f.raw()) * 65536, aspect.raw());
    const std::int64_t a = round_half_up_div(-fa * 65536, depth);
    const std::int64_t b = round_half_up_div(-fa * n, depth);
    if (!fits(m00) || !fits(a) || !fits(b)) return status::bad_argument;
    mat4 m{};
    m.m[0][0] = q16_16::from_raw(static_cast<std::int32_t>(m00));
    m.m[1][1] = f;
    m.m[2][2] = q16_16::from_raw(static_cast<std::int32_t>(a));
    m.m[2][3] = q16_16::from_raw(static_cast<std::int32_t>(b));
    m.m[3][2] = q16_16::from_int(-1);
    out = m;
    return status::ok;
}

status orthographic(q16_16 left, q16_16 right, q16_16 bottom, q16_16 top, q16_16 near_plane, q16_16 far_plane,
                    mat4& out) {
    const std::int64_t w = std::int64_t(right.raw()) - left.raw();
    const std::int64_t h = std::int64_t(top.raw()) - bottom.raw();
    const std::int64_t d = std::int64_t(far_plane.raw()) - near_plane.raw();
    if (w <= 0 || h <= 0 || d <= 0) return status::bad_argument;
    constexpr std::int64_t two_q32 = std::int64_t(2) << 32;  // 2.0 with 32 fraction bits
    const std::int64_t e[6] = {
        round_half_up_div(two_q32, w),                                                  // 2 / (r - l)
        round_half_up_div(-(std::int64_t(right.raw()) + left.raw()) * 65536, w),       // -(r + l) / (r - l)
        round_half_up_div(two_q32, h),                                                  // 2 / (t - b)
        round_half_up_div(-(std::int64_t(top.raw()) + bottom.raw()) * 65536, h),       // -(t + b) / (t - b)
        round_half_up_div(-(std::int64_t(1) << 32), d),                                 // -1 / (f - n)
        round_half_up_div(-std::int64_t(near_plane.raw()) * 65536, d),                  // -n / (f - n)
    };
    for (std::int64_t v : e)
        if (!fits(v)) return status::bad_argument;
    auto q = [](std::int64_t v) { return q16_16::from_raw(static_cast<std::int32_t>(v)); };
    mat4 m{};
    m.m[0][0] = q(e[0]);
    m.m[0][3] = q(e[1]);
    m.m[1][1] = q(e[2]);
    m.m[1][3] = q(e[3]);
    m.m[2][2] = q(e[4]);
    m.m[2][3] = q(e[5]);
    m.m[3][3] = q16_16::one();
    out = m;
    return status::ok;
}

} // namespace q3d
