// libFuzzer entry for the public draw calls: fuzzed meshes (positions, indices,
// normals, scale), transforms (the scene's framing from fuzzed camera values, or raw fuzzed matrices),
// configs (viewport, clip, sub_bits, cull, mode, k, budget, features), lights and materials, and
// target and depth-buffer sizes, origins and strides, drawn through q3d/scene.hpp and shade/draw.hpp
// into guarded buffers. Checks: no crash or UB (ASan, UBSan), the canaries around both buffers and the
// stride padding beyond each row untouched (no write outside the target, ever), no depth written
// outside the depth buffer's rows, and a kernel missing a feature the lighting needs refused with
// status::unsupported. The scene path too: its fast-path memory (fuzzed sizes, too small at times,
// canaries past its end), draw_bands, and draw after the mesh's positions are taken away.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "q3d/scene.hpp"

namespace {

struct reader {
    const std::uint8_t* p;
    std::size_t n;
    std::uint32_t u8() { return n > 0 ? (--n, *p++) : 0u; }
    std::uint32_t u16() { return (u8() << 8) | u8(); }
    std::uint32_t u32() { return (u16() << 16) | u16(); }
    std::int32_t i32() {
        const std::uint32_t u = u32();
        std::int32_t v;
        std::memcpy(&v, &u, sizeof v);
        return v;
    }
    std::int16_t i16() { return static_cast<std::int16_t>(static_cast<std::int32_t>(u16()) - 32768); }
    int range(int lo, int hi) { return lo + static_cast<int>(u16() % static_cast<std::uint32_t>(hi - lo + 1)); }
};

[[noreturn]] void fail(const char* what) {
    (void)what;
    std::abort();
}

constexpr std::uint16_t sentinel = 0xBEEF;
constexpr std::size_t guard = 256;

// stride * rows entries of T between two guards of sentinels; columns >= width are padding.
template <class T>
struct guarded {
    std::vector<std::uint16_t> raw;
    int width, rows, stride;
    guarded(int w, int r, int s) : raw(std::size_t(s) * std::size_t(r) + 2 * guard, sentinel), width(w), rows(r), stride(s) {}
    T* data() { return reinterpret_cast<T*>(raw.data() + guard); }
    void check() const {
        for (std::size_t i = 0; i < guard; ++i)
            if (raw[i] != sentinel || raw[raw.size() - 1 - i] != sentinel) fail("write outside the buffer");
        for (int y = 0; y < rows; ++y)
            for (int x = width; x < stride; ++x)
                if (raw[guard + std::size_t(y) * std::size_t(stride) + std::size_t(x)] != sentinel)
                    fail("write into the stride padding");
    }
};

constexpr int max_vertices = 48, max_triangles = 64;

struct fuzz_mesh {
    std::int16_t pos[3 * max_vertices], nrm[3 * max_vertices];
    std::uint16_t idx[3 * max_triangles];
    q3d::mesh m{};
};

void read_mesh(reader& r, fuzz_mesh& fm) {
    const std::uint32_t nv = static_cast<std::uint32_t>(r.range(1, max_vertices));
    const std::uint32_t nt = static_cast<std::uint32_t>(r.range(0, max_triangles));
    const std::uint32_t shape = r.u8();
    for (std::uint32_t i = 0; i < 3 * nv; ++i) {
        const std::int16_t v = r.i16();
        fm.pos[i] = (shape & 1u) ? v : static_cast<std::int16_t>(v / 4);  // often within [-0.5, 0.5)
        fm.nrm[i] = r.i16();
    }
    for (std::uint32_t i = 0; i < 3 * nt; ++i) {
        const std::uint32_t v = r.u8();
        fm.idx[i] = static_cast<std::uint16_t>((shape & 2u) ? v : v % nv);  // sometimes out of range
    }
    fm.m = q3d::mesh{};
    fm.m.positions = fm.pos;
    fm.m.normals = (shape & 4u) ? fm.nrm : nullptr;
    fm.m.indices = fm.idx;
    fm.m.vertex_count = nv;
    fm.m.triangle_count = nt;
    fm.m.scale = q3d::q16_16::from_raw(r.i32());
}

q3d::q16_16 q(std::int32_t raw) { return q3d::q16_16::from_raw(raw); }

template <int L>
void read_lights(reader& r, q3d::scene<L, 9>& sc) {
    sc.lights = q3d::shade::light_set<L>{};
    const int count = r.range(0, L);
    for (int i = 0; i < count; ++i) {
        q3d::shade::light l{};
        l.kind = (r.u8() & 1u) ? q3d::shade::light_kind::point : q3d::shade::light_kind::directional;
        l.vector = {q(r.i32() >> (r.u8() % 24)), q(r.i32() >> (r.u8() % 24)), q(r.i32() >> (r.u8() % 24))};
        l.color = {static_cast<std::uint8_t>(r.u8()), static_cast<std::uint8_t>(r.u8()), static_cast<std::uint8_t>(r.u8())};
        (void)sc.lights.add(l);
    }
    sc.lights.viewer = (r.u8() & 1u) ? q3d::shade::viewer_kind::local : q3d::shade::viewer_kind::infinite;
    sc.material.diffuse = {static_cast<std::uint8_t>(r.u8()), 90, 200};
    sc.material.specular = {static_cast<std::uint8_t>(r.u8()), static_cast<std::uint8_t>(r.u8()), 0};
    sc.material.shininess = r.range(0, q3d::shade::max_shininess + 1);
}

// The camera: the scene's framing of fuzzed values, then sometimes raw fuzzed matrices on top.
template <int L>
bool read_camera(reader& r, q3d::scene<L, 9>& sc, int width, int height) {
    sc.fov_y = static_cast<std::uint16_t>(r.u16());
    sc.fill = q(static_cast<std::int32_t>(r.u32() % 70000u));
    sc.yaw = static_cast<std::uint16_t>(r.u16());
    sc.pitch = static_cast<std::uint16_t>(r.u16());
    sc.cull = static_cast<q3d::cull_mode>(r.u8() % 3u);
    sc.sub_bits = (r.u8() & 7u) == 0 ? static_cast<int>(r.u8()) - 8 : 4 + static_cast<int>(r.u8() % 5u);
    if (q3d::prepare(sc, width, height) != q3d::status::ok) return false;
    const std::uint32_t how = r.u8();
    if (how & 1u) {  // raw matrices: anything, or small entries
        for (auto* m : {&sc.st.xf.mvp, &sc.st.xf.model_view})
            for (auto& row : m->m)
                for (auto& e : row) e = q((how & 2u) ? r.i32() : r.i32() >> 12);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) sc.st.normal_matrix.m[i][j] = sc.st.xf.model_view.m[i][j];
    }
    if (how & 4u) {  // viewport and clip anywhere, relative to the target or not
        sc.cfg.viewport_x = r.range(-400, 400);
        sc.cfg.viewport_y = r.range(-400, 400);
        sc.cfg.width = r.range(-4, 1200);
        sc.cfg.height = r.range(-4, 1200);
    }
    const std::uint32_t clip = r.u8() % 3u;
    if (clip == 1) sc.cfg.raster.clip = q3d::rect{0, 0, sc.cfg.width, sc.cfg.height};  // the frame's clip
    if (clip == 2) sc.cfg.raster.clip = q3d::rect{r.range(-500, 1500), r.range(-500, 1500), r.range(-500, 1500), r.range(-500, 1500)};
    return true;
}

// The scene's fast-path memory (scene.hpp), of fuzzed sizes, with canaries past its end.
struct fuzz_memory {
    static constexpr std::uint32_t canary = 0xC0FFEE11u;
    std::vector<std::uint32_t> vertices;
    std::vector<std::uint16_t> bins;
    std::size_t vertex_words = 0, bin_entries = 0;
    void give(reader& r, q3d::scene<2, 9>& sc, int band_lines) {
        const std::size_t want_words = q3d::scene_vertex_bytes(sc.model.vertex_count) / 4;
        const std::size_t want_bins = q3d::scene_bin_entries(sc.model.triangle_count, sc.cfg.viewport_y + sc.cfg.height,
                                                             band_lines);
        const std::uint32_t how = r.u8();
        vertex_words = (how & 1u) ? want_words : want_words * (r.u8() % 4u) / 3u;  // sometimes too small
        bin_entries = (how & 2u) ? want_bins : want_bins * (r.u8() % 4u) / 3u;
        vertices.assign(vertex_words + 16, canary);
        bins.assign(bin_entries + 16, static_cast<std::uint16_t>(canary));
        sc.memory = {vertices.data(), vertex_words * 4, (how & 4u) ? nullptr : bins.data(), bin_entries};
        if (how & 8u) sc.memory = {};
    }
    void check() const {
        for (std::size_t i = vertex_words; i < vertices.size(); ++i)
            if (vertices[i] != canary) fail("write past the vertex memory");
        for (std::size_t i = bin_entries; i < bins.size(); ++i)
            if (bins[i] != static_cast<std::uint16_t>(canary)) fail("write past the bins");
    }
};

template <class Target, class Depth>
void draw_all(reader& r, q3d::scene<2, 9>& sc, Target& t, Depth* z) {
    sc.mode = static_cast<q3d::shading>(r.u8() % 5u);
    sc.segment_k = static_cast<int>(r.u8()) - 8;
    sc.budget_q8 = r.u32() >> (r.u8() % 32);
    (void)q3d::draw(sc, t, z);
    // A kernel compiled for fuzzed features: refused exactly when it misses one the lighting needs.
    const unsigned want = r.u8() & q3d::shade::kernel_features;
    const q3d::status s = q3d::shade::with_features(want, [&](auto f) {
        return q3d::shade::draw_phong<decltype(f)::value>(sc.model, sc.st, sc.cfg, sc.lt, sc.spec, t, z);
    });
    if ((sc.lt.features & ~want) != 0 && s != q3d::status::unsupported) fail("missing feature accepted");
}

// The prepared frame through draw_bands into guarded bands, with or without the memory.
void draw_banded(reader& r, q3d::scene<2, 9>& sc, int band_lines) {
    const int w = sc.cfg.width;
    if (w <= 0 || w > 1200 || sc.cfg.height <= 0) return;
    guarded<q3d::rgb565> color(w, band_lines, w);
    guarded<std::uint16_t> depth(w, band_lines, w);
    const bool with_depth = (r.u8() & 1u) != 0;
    int bands = 0;
    (void)q3d::draw_bands(sc, color.data(), with_depth ? depth.data() : nullptr, band_lines,
                          [&](const q3d::framebuffer<q3d::rgb565>&) {
                              return ++bands < 64 ? q3d::status::ok : q3d::status::timeout;  // enough bands
                          });
    color.check();
    depth.check();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    reader r{data, size};
    static fuzz_mesh fm;
    read_mesh(r, fm);
    // The target: w x rows at origin y0 with a stride; the frame the scene is prepared for: fw x fh.
    const int w = r.range(1, 300), rows = r.range(1, 64), y0 = r.range(-80, 320), stride = w + r.range(0, 8);
    const int fw = r.range(1, 320), fh = r.range(1, 320);
    q3d::scene<2, 9> sc;
    sc.model = fm.m;
    read_lights(r, sc);
    if (!read_camera(r, sc, fw, fh)) return 0;
    guarded<q3d::rgb565> color(w, rows, stride);
    q3d::framebuffer<q3d::rgb565> fb(color.data(), w, rows, stride, y0);
    if (r.u8() & 1u) {
        // A depth buffer of its own size and origin (the draw must stay inside both).
        const int dw = (r.u8() & 1u) ? w : r.range(1, 300), drows = (r.u8() & 1u) ? rows : r.range(1, 64);
        const int dy0 = (r.u8() & 1u) ? y0 : r.range(-80, 320);
        guarded<std::uint16_t> depth(dw, drows, dw + 3);
        q3d::depth_buffer z(depth.data(), dw, drows, dw + 3, dy0);
        z.clear();
        draw_all(r, sc, fb, &z);
        depth.check();
    } else {
        draw_all(r, sc, fb, static_cast<q3d::no_depth*>(nullptr));
    }
    color.check();
    // The front door with its memory, full frame and in bands, then with the positions gone (what
    // prepare refused must be refused by draw too).
    const int band_lines = r.range(1, 16);
    fuzz_memory mem;
    mem.give(r, sc, band_lines);
    draw_all(r, sc, fb, static_cast<q3d::no_depth*>(nullptr));
    draw_banded(r, sc, band_lines);
    mem.check();
    color.check();
    if (r.u8() & 1u) {
        sc.model.positions = nullptr;
        if (q3d::draw(sc, fb, nullptr) == q3d::status::ok && sc.model.vertex_count > 0) fail("null positions drawn");
    }
    return 0;
}
