// bench/m0/m0_bench.cpp - one Cortex-M benchmark program: every row of its shading mode (bench_modes.hpp)
// on the three scenes, full frame and in bands, each printed with its instruction count and frame CRC.
// bench/m0/run.sh builds it for cortex-m0, cortex-m4f and the host, runs it (qemu-system-arm
// -icount shift=0) and requires the host's CRCs. Output lines (comma-separated):
//   calibration,EXPECTED,MEASURED       the known loop (counter.hpp)
//   static,BYTES                        static RAM besides the frame buffers and the vertex memory pools
//   memory,KIND                         the vertex memory the draws get (scene_memory, q3d/scene.hpp)
//   row,SCENE,MODE,K,BUDGET,BAND_LINES,INSTRUCTIONS,PIXELS,RAM_BYTES,CRC32,STACK_BYTES,VERTEX_BYTES
//   error,SCENE,MODE,STATUS             a draw that did not return ok (the program then exits 1)
// INSTRUCTIONS: clearing the colour and depth buffers (or each band) and drawing, not the CRC;
// PIXELS: pixels the mesh covers (depth written); RAM_BYTES: colour + depth (frame or band) + the
// vertex memory (the scene's: frame vertices, and bins in bands) + the program's other static RAM (the
// scene with its specular table) + the stack high-water.
// Every frame is drawn through the front door: q3d::draw<Mode, Features>(scene, ...) (q3d/scene.hpp).
#include <cstdint>
#include <new>

#include "bench_modes.hpp"
#include "counter.hpp"
#include "m0_bunny.hpp"
#include "m0_icosphere.hpp"
#include "m0_sphere.hpp"
#include "m0_teapot.hpp"
#include "q3d/band.hpp"
#include "q3d/crc32.hpp"
#include "q3d/draw2d.hpp"
#include "text_out.hpp"

#if defined(Q3D_FW_BAREMETAL)
extern "C" std::uint32_t __bss_start, __bss_end, __data_start, __data_end;
#endif

namespace m0bench {
namespace {

constexpr int pixel_count = frame_width * frame_height;
// The three standard scenes and the 80-face icosphere (large triangles).
constexpr const char* scene_names[] = {"bunny", "teapot", "sphere", "icosphere"};
constexpr const q3d::mesh* scene_meshes[] = {&m0_bunny, &m0_teapot, &m0_sphere, &m0_icosphere};
constexpr int scene_count = 4;
constexpr int band_choices[] = {0, 8, 16};
constexpr std::uint32_t max_of(std::uint32_t a, std::uint32_t b) { return a > b ? a : b; }
constexpr std::uint32_t max_vertices = max_of(m0_bunny.vertex_count, max_of(m0_teapot.vertex_count, m0_sphere.vertex_count));
constexpr std::uint32_t max_triangles =
    max_of(m0_bunny.triangle_count, max_of(m0_teapot.triangle_count, m0_sphere.triangle_count));
constexpr int fewest_lines = 8;  // the smallest band choice: the most bands

q3d::rgb565 color_buffer[pixel_count];
std::uint16_t depth_buffer[pixel_count];
alignas(8) std::uint8_t vertex_pool[max_vertices * pool_vertex_bytes()];
std::uint16_t bin_pool[q3d::scene_bin_entries(max_triangles, frame_height, fewest_lines)];
// The scene is built in place in main(), in .bss: a global q3d::scene, with its default member
// initializers, would be constant-initialized into .data, its 2.7 KB of initial values in flash.
alignas(bench_scene) std::uint8_t scene_storage[sizeof(bench_scene)];
bench_scene* scene_in_storage = nullptr;

#if M0_BENCH_MODE == 6
// The rows pass's memory (shade/rows.hpp), for the full frame: 8 bytes a pixel, 6 a triangle.
std::int16_t row_normals[3 * pixel_count];
std::uint16_t row_surfaces[pixel_count];
std::uint16_t row_triangles[max_triangles][3];
constexpr std::uint32_t rows_bytes(int lines) {
    return static_cast<std::uint32_t>(q3d::shade::rows_buffer_bytes(frame_width, lines, int(max_triangles)));
}
#else
constexpr std::uint32_t rows_bytes(int) { return 0; }
#endif

// The scene's memory for a frame: the vertices, and the bins in bands (band_lines > 0).
void set_memory(int band_lines) {
    scene_in_storage->memory = {vertex_pool, sizeof vertex_pool, band_lines > 0 ? bin_pool : nullptr,
                    band_lines > 0 ? sizeof bin_pool / sizeof bin_pool[0] : 0, {}};
#if M0_BENCH_MODE == 6
    scene_in_storage->memory.rows = {row_normals, row_surfaces, row_triangles, frame_width,
                                     band_lines > 0 ? band_lines : frame_height, 0, int(max_triangles)};
#endif
}

// Bin-list bytes of a frame in `bands` bands (0 for a full frame).
constexpr std::uint32_t bin_bytes(std::uint32_t triangles, int bands) {
    return bands > 1 ? static_cast<std::uint32_t>(q3d::band_bin_entries(triangles, bands) * sizeof(std::uint16_t)) : 0;
}

struct result {
    q3d::status status = q3d::status::ok;
    std::uint64_t instructions = 0;
    std::uint32_t pixels = 0, crc = 0, stack = 0;
};

// The finished rows (or band) into the CRC and the covered-pixel count.
void consume(q3d::crc32& crc, std::uint32_t& pixels, const q3d::rgb565* color, const std::uint16_t* depth, int count) {
    crc.add(color, static_cast<std::uint32_t>(count) * sizeof(q3d::rgb565));
    for (int i = 0; i < count; ++i) pixels += depth[i] != 0xFFFFu ? 1u : 0u;
}

result full_frame(const row& r) {
    result res;
    q3d::crc32 crc;
    const std::uint64_t t0 = instructions_now();
    q3d::framebuffer<q3d::rgb565> fb(color_buffer, frame_width, frame_height);
    q3d::depth_buffer z(depth_buffer, frame_width, frame_height);
    q3d::clear(fb, q3d::rgb565::from_rgb8(0, 0, 0));
    z.clear(0xFFFF);
    res.status = draw(*scene_in_storage, r, fb, &z);
    res.instructions = instructions_now() - t0;
    consume(crc, res.pixels, color_buffer, depth_buffer, pixel_count);
    res.crc = crc.value();
    return res;
}

result banded_frame(const row& r) {
    result res;
    q3d::crc32 crc;
    std::uint64_t outside = 0;  // the CRC's instructions, taken out of the frame's
    const std::uint64_t t0 = instructions_now();
    res.status = q3d::render_bands<q3d::rgb565>(
        frame_width, frame_height, r.band_lines, color_buffer, depth_buffer,
        [&r](q3d::framebuffer<q3d::rgb565>& band, q3d::depth_buffer* z) {
            q3d::clear(band, q3d::rgb565::from_rgb8(0, 0, 0));
            return draw(*scene_in_storage, r, band, z);
        },
        [&](const q3d::framebuffer<q3d::rgb565>& band) {
            const std::uint64_t c0 = instructions_now();
            consume(crc, res.pixels, color_buffer, depth_buffer, band.width() * band.height());
            outside += instructions_now() - c0;
            return q3d::status::ok;
        });
    res.instructions = instructions_now() - t0 - outside;
    res.crc = crc.value();
    return res;
}

std::uint32_t static_ram_besides_frame() {
#if defined(Q3D_FW_BAREMETAL)
    const auto bytes = [](const std::uint32_t* a, const std::uint32_t* b) {
        return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(b) - reinterpret_cast<std::uintptr_t>(a));
    };
    return bytes(&__bss_start, &__bss_end) + bytes(&__data_start, &__data_end) -
           static_cast<std::uint32_t>(sizeof color_buffer + sizeof depth_buffer + sizeof vertex_pool +
                                      sizeof bin_pool + rows_bytes(frame_height));
#else
    return 0;
#endif
}

void print_row(const row& r, const result& res) {
    line l;
    if (res.status != q3d::status::ok) {
        l.text("error,").text(scene_names[r.scene]).sep().text(mode_names[int(r.shading)]).sep();
        l.text(q3d::to_string(res.status)).end();
        return;
    }
    const int lines = r.band_lines > 0 ? r.band_lines : frame_height;
    const int bands = r.band_lines > 0 ? (frame_height + r.band_lines - 1) / r.band_lines : 1;
    const std::uint32_t cache =
        scene_in_storage->model.vertex_count * vertex_bytes(r.shading) +
        bin_bytes(scene_in_storage->model.triangle_count, bands) + (r.shading == mode::rows_combined ? rows_bytes(lines) : 0);
    const auto ram = static_cast<std::uint64_t>(q3d::band_bytes<q3d::rgb565>(frame_width, lines, true)) + cache +
                     static_ram_besides_frame() + res.stack;
    l.text("row,").text(scene_names[r.scene]).sep().text(mode_names[int(r.shading)]).sep();
    if (r.shading == mode::combined || r.shading == mode::rows_combined) l.num(static_cast<std::uint64_t>(r.k));
    l.sep();
    if (r.shading == mode::adaptive) l.budget(r.budget_q8);
    l.sep().num(static_cast<std::uint64_t>(r.band_lines)).sep().num(res.instructions).sep().num(res.pixels).sep();
    l.num(ram).sep().hex32(res.crc).sep().num(res.stack).sep().num(cache).end();
}

bool run_row(const row& r) {
    set_memory(r.band_lines);
    std::uint32_t* const stack_low = fill_stack();
    result res = r.band_lines > 0 ? banded_frame(r) : full_frame(r);
    res.stack = stack_high_water(stack_low);
    print_row(r, res);
    return res.status == q3d::status::ok;
}

// The rows of one mode and scene: full frame first, with the accuracy-for-speed trade rows in order when
// M0_BENCH_TRADE_ROWS (combined k = 1..6, adaptive 0.5 .. 8 LSB), then bands at the standard settings
// (combined k = 3, adaptive 1 and 4 LSB).
bool run_mode(int s, mode m) {
#if defined(M0_BENCH_PROFILE_ROW)
    // One full-frame row only (bench/m0/profile.sh): the scene's standard settings.
    return run_row({s, m, 3, M0_BENCH_PROFILE_ROW, 0});
#endif
#if defined(M0_BENCH_TRADE_ROWS)
    const int ks[] = {1, 2, 3, 4, 5, 6};
    const std::uint32_t budgets[] = {128, 256, 512, 1024, 2048};
#else
    const int ks[] = {3};
    const std::uint32_t budgets[] = {256, 1024};
#endif
    const std::uint32_t budgets_std[] = {256, 1024};
    bool ok = true;
    for (int band : band_choices) {
        if (m == mode::combined || m == mode::rows_combined) {
            for (int k : ks)
                if (band == 0 || k == 3) ok = run_row({s, m, k, 0, band}) && ok;
        } else if (m == mode::adaptive) {
            for (std::uint32_t b : budgets)
                if (band == 0 || b == budgets_std[0] || b == budgets_std[1]) ok = run_row({s, m, 0, b, band}) && ok;
        } else {
            ok = run_row({s, m, 0, 0, band}) && ok;
        }
    }
    return ok;
}

} // namespace
} // namespace m0bench

int main() {
    using namespace m0bench;
    start_counter();
    scene_in_storage = new (scene_storage) bench_scene;
    const calibration c = calibrate();
    line().text("calibration,").num(c.expected).sep().num(c.measured).end();
    line().text("static,").num(static_ram_besides_frame()).end();
    line().text("memory,").text("scene_memory").end();
    bool ok = true;
    for (int s = 0; s < scene_count; ++s) {
#if defined(M0_BENCH_PROFILE_SCENE)
        if (s != M0_BENCH_PROFILE_SCENE) continue;
#endif
        if (make_scene(*scene_meshes[s], *scene_in_storage) != q3d::status::ok) {
            line().text("error,").text(scene_names[s]).text(",setup,scene").end();
            return 1;
        }
        for (int m = 0; m < mode_count; ++m)
            if (linked(mode(m))) ok = run_mode(s, mode(m)) && ok;
    }
    return ok ? 0 : 1;
}
