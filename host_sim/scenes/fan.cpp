// host_sim/scenes/fan.cpp - the watertightness scene: a triangle fan covering the square
// [-2, 2) x [-2, 2) in the z = 0 plane (q2_14 raw -32767..32767), facing +z (the camera).
//
// The fan's centre and its spokes' rim points are random raw q2_14 values from the seed, so after
// projection they fall at arbitrary subpixel positions; the rim runs counter-clockwise (seen from +z)
// through the four corners, so the fan covers the whole square with no gap and no overlap. The square
// reaches past the [-1, 1] a scene camera frames, so the fan covers the whole viewport and beyond: a
// correct rasterizer writes every pixel exactly once (`--view overdraw` must be 1 everywhere).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "scenes/scene_builders.hpp"

namespace q3d::sim {

namespace {

constexpr std::int32_t edge = 32767;      // the square's half side in raw q2_14 (just under 2.0)
constexpr int spokes = 61;                // random rim points besides the 4 corners
constexpr std::int32_t centre_range = 4096;  // the centre lies within +-0.25

// SplitMix32-like generator: small, specified, the same on every host.
struct rng {
    std::uint32_t s;
    std::uint32_t next() {
        std::uint32_t z = (s += 0x9E3779B9u);
        z = (z ^ (z >> 16)) * 0x85EBCA6Bu;
        z = (z ^ (z >> 13)) * 0xC2B2AE35u;
        return z ^ (z >> 16);
    }
    std::int32_t in(std::int32_t lo, std::int32_t hi) {  // [lo, hi]
        return lo + static_cast<std::int32_t>(next() % std::uint32_t(hi - lo + 1));
    }
};

// A point on the square's boundary by its distance t along it, counter-clockwise from (edge, -edge).
void rim_point(std::int64_t t, std::int32_t& x, std::int32_t& y) {
    const std::int64_t side = 2 * std::int64_t(edge);
    const int s = static_cast<int>(t / side);
    const std::int32_t d = static_cast<std::int32_t>(t % side);
    switch (s) {
    case 0: x = edge; y = -edge + d; break;   // right side, going up
    case 1: x = edge - d; y = edge; break;    // top, going left
    case 2: x = -edge; y = edge - d; break;   // left, going down
    default: x = -edge + d; y = -edge; break; // bottom, going right
    }
}

} // namespace

host_mesh build_fan(std::uint32_t seed) {
    rng r{seed};
    const std::int64_t perimeter = 8 * std::int64_t(edge);
    std::vector<std::int64_t> ts = {0, perimeter / 4, perimeter / 2, 3 * perimeter / 4};  // the corners
    for (int i = 0; i < spokes; ++i) ts.push_back(std::int64_t(r.next() % std::uint32_t(perimeter)));
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());

    host_mesh m;
    const std::int32_t cx = r.in(-centre_range, centre_range), cy = r.in(-centre_range, centre_range);
    m.positions = {static_cast<std::int16_t>(cx), static_cast<std::int16_t>(cy), 0};
    for (std::int64_t t : ts) {
        std::int32_t x = 0, y = 0;
        rim_point(t, x, y);
        m.positions.insert(m.positions.end(), {static_cast<std::int16_t>(x), static_cast<std::int16_t>(y), 0});
    }
    const std::uint16_t n = static_cast<std::uint16_t>(ts.size());
    for (std::uint16_t i = 0; i < n; ++i)
        m.indices.insert(m.indices.end(), {0, static_cast<std::uint16_t>(1 + i), static_cast<std::uint16_t>(1 + (i + 1) % n)});
    m.normals.clear();
    for (std::size_t v = 0; v < m.positions.size() / 3; ++v) m.normals.insert(m.normals.end(), {0, 0, 16384});
    return m;
}

} // namespace q3d::sim
