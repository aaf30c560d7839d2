// bench/m0/vertex_memory.hpp - the caller-owned vertex memory every benchmark draw gets.
//
// Today's lib/: a vertex cache, clip_vertex<NV>[mesh.vertex_count] (pipeline.hpp), as the simulator's
// render passes it: each draw (each band) transforms every vertex once.
// When lib/ has q3d/geometry/band_frame.hpp (geometry once per vertex per frame, triangles binned by
// band): a band_frame<NV> over frame_vertex<NV>[mesh.vertex_count], with the bin lists for bands and
// without them (bins = nullptr) for a full frame; one type, so one instantiation per kernel.
// The choice is made by __has_include, so the benchmark measures whichever lib/ it is built with;
// the output's `memory,` line says which (m0_bench.cpp).
//
// RAM: ram_bytes() for the mesh and band count of a frame; pool_bytes() sizes the static pools.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/geometry/pipeline.hpp"
#if __has_include("q3d/geometry/band_frame.hpp")
#include "q3d/geometry/band_frame.hpp"
#define M0_BENCH_BAND_FRAME 1
#endif

namespace m0bench {

#if defined(M0_BENCH_BAND_FRAME)
inline constexpr const char* vertex_memory_kind = "band_frame";
template <int NV>
using vertex_entry = q3d::frame_vertex<NV>;
#else
inline constexpr const char* vertex_memory_kind = "clip_vertex cache";
template <int NV>
using vertex_entry = q3d::clip_vertex<NV>;
#endif

[[nodiscard]] constexpr std::uint32_t entry_bytes(int nv) {
    constexpr std::uint32_t bytes[] = {sizeof(vertex_entry<0>), sizeof(vertex_entry<1>), sizeof(vertex_entry<2>),
                                       sizeof(vertex_entry<3>), sizeof(vertex_entry<4>), sizeof(vertex_entry<5>),
                                       sizeof(vertex_entry<6>), sizeof(vertex_entry<7>), sizeof(vertex_entry<8>)};
    return bytes[nv];
}

// Bin-list bytes of a banded frame (0 for a full frame or without band_frame).
[[nodiscard]] constexpr std::uint32_t bin_bytes(std::uint32_t triangles, int bands) {
#if defined(M0_BENCH_BAND_FRAME)
    return bands > 1 ? static_cast<std::uint32_t>(q3d::band_bin_entries(triangles, bands) * sizeof(std::uint16_t)) : 0;
#else
    (void)triangles;
    (void)bands;
    return 0;
#endif
}

// One frame's vertex memory: `pool` holds the vertex entries, `bins` the bin lists.
class vertex_memory {
public:
    constexpr vertex_memory(void* pool, std::uint16_t* bins, std::size_t bin_entries)
        : pool_(pool), bins_(bins), bin_entries_(bin_entries) {}

    // Before each frame: band_lines 0 = full frame.
    void start_frame(int band_lines, int height) {
        band_lines_ = band_lines;
        bands_ = band_lines > 0 ? (height + band_lines - 1) / band_lines : 1;
#if defined(M0_BENCH_BAND_FRAME)
        f0_ = {};
        f3_ = {};
        f6_ = {};
#endif
    }

    // What a draw_* call takes as its `cache` argument for NV varyings.
    template <int NV>
    auto* get() {
#if defined(M0_BENCH_BAND_FRAME)
        q3d::band_frame<NV>& f = frame<NV>();
        if (f.vertices == nullptr) {
            f.vertices = static_cast<q3d::frame_vertex<NV>*>(pool_);
            f.bins = band_lines_ > 0 ? bins_ : nullptr;
            f.band_lines = band_lines_ > 0 ? band_lines_ : 1;
            f.bands = bands_;
            f.bin_entries = bin_entries_;
            f.last_band = -1;
        }
        return &f;
#else
        return static_cast<q3d::clip_vertex<NV>*>(pool_);
#endif
    }

private:
#if defined(M0_BENCH_BAND_FRAME)
    template <int NV>
    q3d::band_frame<NV>& frame() {
        static_assert(NV == 0 || NV == 3 || NV == 6, "a band_frame member for this NV");
        if constexpr (NV == 0) return f0_;
        else if constexpr (NV == 3) return f3_;
        else return f6_;
    }
    q3d::band_frame<0> f0_{};
    q3d::band_frame<3> f3_{};
    q3d::band_frame<6> f6_{};
#endif
    void* pool_;
    std::uint16_t* bins_;
    std::size_t bin_entries_;
    int band_lines_ = 0, bands_ = 1;
};

} // namespace m0bench
