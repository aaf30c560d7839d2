// examples/firmware/host_reference.cpp - on the host only: the same scene drawn in one piece into a
// whole-frame buffer (no bands, no panel), whose bytes must have the CRC the glass received.
#include <cstdint>
#include <vector>

#include "q3d/crc32.hpp"
#include "q3d/scene.hpp"

std::uint32_t host_frame_crc(const q3d::scene<1, 9>& sc) {
    const int w = sc.cfg.width, h = sc.cfg.height;
    std::vector<q3d::rgb565_be> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    std::vector<std::uint16_t> z(px.size(), 0xFFFF);
    q3d::framebuffer<q3d::rgb565_be> fb(px.data(), w, h);
    q3d::depth_buffer db(z.data(), w, h);
    q3d::clear(fb, q3d::rgb565_be::from_rgb8(sc.background.r, sc.background.g, sc.background.b));
    if (q3d::draw<q3d::shading::phong, q3d::shade::feature_specular>(sc, fb, &db) != q3d::status::ok) return 0;
    q3d::crc32 crc;
    crc.add(px.data(), px.size() * sizeof(px[0]));
    return crc.value();
}
