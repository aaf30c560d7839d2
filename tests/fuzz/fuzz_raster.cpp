// libFuzzer entry for triangle setup and rasterization: arbitrary 32-bit vertices, depth, varyings,
// sub_bits, clip rects and cull modes. Checks: no crash or UB (the sanitizers), every span inside the
// clip rect with x0 < x1, rows strictly increasing, bad_argument exactly when the input is out of range,
// and the solid shaders never write outside a small framebuffer. Also fuzzes draw_line and draw_text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "q3d/depth.hpp"
#include "q3d/draw2d.hpp"
#include "q3d/font.hpp"
#include "q3d/raster/rasterize.hpp"
#include "q3d/raster/solid_shader.hpp"

namespace {

struct reader {
    const std::uint8_t* p;
    size_t n;
    std::uint32_t u32() {
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v = (v << 8) | (n > 0 ? (--n, *p++) : 0u);
        return v;
    }
    std::int32_t i32() {
        const std::uint32_t u = u32();
        std::int32_t v;
        std::memcpy(&v, &u, sizeof v);
        return v;
    }
    // Mostly values near the interesting range, sometimes anything.
    std::int32_t coord(int sub_bits) {
        const std::uint32_t sel = u32();
        const std::int32_t raw = i32();
        if ((sel & 3u) == 0 || !q3d::valid_sub_bits(sub_bits)) return raw;
        const std::int64_t lim = q3d::max_vertex_raw(sub_bits) + 2;
        return static_cast<std::int32_t>(static_cast<std::int64_t>(raw) % (lim + 1));
    }
};

void fail(const char* what) {
    (void)what;
    std::abort();
}

constexpr int fb_w = 37, fb_h = 23;

template <int NV>
void fuzz_triangle(reader& r) {
    q3d::raster_config cfg;
    const std::uint32_t mode = r.u32();
    cfg.sub_bits = (mode & 0x80u) ? r.i32() : 4 + static_cast<int>(mode % 5u);
    cfg.cull = static_cast<q3d::cull_mode>((mode >> 8) % 3u);
    const bool small_clip = (mode & 0x10000u) != 0;
    if (small_clip) {
        cfg.clip = q3d::rect{0, 0, fb_w, fb_h};
    } else {
        cfg.clip = q3d::rect{r.i32(), r.i32(), r.i32(), r.i32()};
        // Bound the work of one input: a clip at most 4096 rows tall.
        if (static_cast<std::int64_t>(cfg.clip.y1) - cfg.clip.y0 > 4096) cfg.clip.y1 = cfg.clip.y0 + 4096;
    }
    q3d::screen_vertex<NV> v[3]{};
    bool in_range = q3d::valid_sub_bits(cfg.sub_bits);
    for (auto& x : v) {
        x.x = r.coord(cfg.sub_bits);
        x.y = r.coord(cfg.sub_bits);
        x.z = static_cast<std::uint16_t>(r.u32());
        for (int i = 0; i < NV; ++i) x.v[i] = static_cast<std::int32_t>(r.i32() % 40000);
        const std::int64_t lim = q3d::max_vertex_raw(cfg.sub_bits);
        if (std::llabs(x.x) > lim || std::llabs(x.y) > lim) in_range = false;
        for (int i = 0; i < NV; ++i)
            if (x.v[i] < -32767 || x.v[i] > 32767) in_range = false;
    }
    int last_y = INT32_MIN;
    bool first = true;
    const q3d::status st = q3d::rasterize_triangle(v[0], v[1], v[2], cfg, [&](const q3d::span<NV>& s) {
        if (s.x0 >= s.x1 || s.x0 < cfg.clip.x0 || s.x1 > cfg.clip.x1 || s.y < cfg.clip.y0 || s.y >= cfg.clip.y1)
            fail("span outside the clip");
        if (!first && s.y <= last_y) fail("rows out of order");
        first = false;
        last_y = s.y;
    });
    if ((st == q3d::status::ok) != in_range) fail("status does not match the range check");
    if (st != q3d::status::ok && !first) fail("spans emitted with an error status");

    if (small_clip && in_range) {  // the shaders on a real, tight buffer (ASan sees any stray write)
        static q3d::rgb565 px[fb_w * fb_h];
        static std::uint16_t zb[fb_w * fb_h];
        q3d::framebuffer<q3d::rgb565> fb(px, fb_w, fb_h);
        q3d::depth_buffer db(zb, fb_w, fb_h);
        db.clear();
        q3d::solid_shader<q3d::framebuffer<q3d::rgb565>, q3d::depth_buffer> sh(fb, db, q3d::rgb565{0xFFFF});
        if (q3d::rasterize_triangle(v[0], v[1], v[2], cfg, sh) != q3d::status::ok) fail("second run differs");
    }
}

void fuzz_overlay(reader& r) {
    static q3d::gray8 px[fb_w * fb_h];
    q3d::framebuffer<q3d::gray8> fb(px, fb_w, fb_h, fb_w, static_cast<int>(r.u32() % 64u) - 32);
    // The framebuffer's rows are [y0, y0 + fb_h): draws must stay inside them.
    (void)q3d::draw_line(fb, r.i32(), r.i32(), r.i32(), r.i32(), q3d::gray8{1});
    const std::int32_t x = r.i32(), y = r.i32();
    char text[9];
    for (char& c : text) c = static_cast<char>(r.u32());
    text[8] = '\0';
    q3d::draw_text(fb, x % 100, y % 100, text, q3d::gray8{2}, static_cast<int>(r.u32() % 6u));
    q3d::fill_rect(fb, q3d::rect{r.i32(), r.i32(), r.i32(), r.i32()}, q3d::gray8{3});
    q3d::hline(fb, r.i32(), r.i32(), r.i32(), q3d::gray8{4});
    q3d::vline(fb, r.i32(), r.i32(), r.i32(), q3d::gray8{5});
    (void)q3d::text_width(text, static_cast<int>(r.u32()));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    reader r{data, size};
    switch (r.u32() % 4u) {
    case 0: fuzz_triangle<0>(r); break;
    case 1: fuzz_triangle<3>(r); break;
    case 2: fuzz_triangle<8>(r); break;
    default: fuzz_overlay(r); break;
    }
    return 0;
}
