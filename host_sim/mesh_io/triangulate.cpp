// host_sim/mesh_io/triangulate.cpp - ear clipping in the best-fit plane.
#include "mesh_io/triangulate.hpp"

#include <cmath>

namespace q3d::sim {

namespace {

struct p2 {
    double x, y;
};

double cross2(p2 o, p2 a, p2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Newell's normal: robust for non-planar and concave polygons; its length is twice the area.
raw_vec3 newell_normal(const std::vector<raw_vec3>& pos, const std::vector<std::uint32_t>& c) {
    raw_vec3 n;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const raw_vec3& a = pos[c[i]];
        const raw_vec3& b = pos[c[(i + 1) % c.size()]];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

// Project onto the plane with normal n, in a basis (u, v) with u x v = n so the winding is kept.
std::vector<p2> project(const std::vector<raw_vec3>& pos, const std::vector<std::uint32_t>& c, raw_vec3 n) {
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    n = {n.x / len, n.y / len, n.z / len};
    // Any vector not parallel to n gives u.
    raw_vec3 a = std::fabs(n.x) < 0.9 ? raw_vec3{1, 0, 0} : raw_vec3{0, 1, 0};
    raw_vec3 u = {a.y * n.z - a.z * n.y, a.z * n.x - a.x * n.z, a.x * n.y - a.y * n.x};
    const double ul = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
    u = {u.x / ul, u.y / ul, u.z / ul};
    const raw_vec3 v = {n.y * u.z - n.z * u.y, n.z * u.x - n.x * u.z, n.x * u.y - n.y * u.x};
    std::vector<p2> out;
    out.reserve(c.size());
    for (std::uint32_t i : c) {
        const raw_vec3& p = pos[i];
        out.push_back({p.x * u.x + p.y * u.y + p.z * u.z, p.x * v.x + p.y * v.y + p.z * v.z});
    }
    return out;
}

bool inside_or_on(p2 p, p2 a, p2 b, p2 c) {
    return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

void fan(const std::vector<std::uint32_t>& ring, std::vector<std::uint32_t>& out) {
    for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
        out.push_back(ring[0]);
        out.push_back(ring[i]);
        out.push_back(ring[i + 1]);
    }
}

// Point-in-triangle tests allowed per polygon, n^2 * 16: plenty for real polygons (which find an ear
// within a few tries), and a bound on what a hostile file can make the loader do.
std::size_t test_budget(std::size_t n) { return n * n * 16; }

bool is_ear(const std::vector<p2>& pts, const std::vector<std::uint32_t>& ring, std::size_t i, std::size_t& tests) {
    const std::size_t n = ring.size();
    const std::uint32_t ia = ring[(i + n - 1) % n], ib = ring[i], ic = ring[(i + 1) % n];
    const p2 a = pts[ia], b = pts[ib], c = pts[ic];
    if (cross2(a, b, c) <= 0) return false;  // reflex or degenerate corner
    for (std::uint32_t k : ring) {
        if (k == ia || k == ib || k == ic) continue;
        const p2 p = pts[k];
        // Corners that coincide with the ear's corners (touching polygons) do not block it.
        if ((p.x == a.x && p.y == a.y) || (p.x == b.x && p.y == b.y) || (p.x == c.x && p.y == c.y)) continue;
        ++tests;
        if (inside_or_on(p, a, b, c)) return false;
    }
    return true;
}

} // namespace

bool triangulate_polygon(const std::vector<raw_vec3>& positions, const std::vector<std::uint32_t>& corners,
                         std::vector<std::uint32_t>& out) {
    const std::size_t n = corners.size();
    std::vector<std::uint32_t> ring(n);
    for (std::size_t i = 0; i < n; ++i) ring[i] = static_cast<std::uint32_t>(i);
    if (n < 3) return true;
    if (n == 3 || n > max_ear_clip_corners) {
        fan(ring, out);
        return n <= max_ear_clip_corners;
    }
    const raw_vec3 normal = newell_normal(positions, corners);
    if (!(normal.x * normal.x + normal.y * normal.y + normal.z * normal.z > 0)) {
        fan(ring, out);  // no area (all corners collinear or coincident): nothing better exists
        return true;
    }
    const std::vector<p2> pts = project(positions, corners, normal);
    std::size_t i = 0, misses = 0, tests = 0;
    const std::size_t budget = test_budget(n);
    while (ring.size() > 3) {
        if (tests > budget) {  // pathological input: finish with a fan rather than spend unbounded time
            fan(ring, out);
            return true;
        }
        if (is_ear(pts, ring, i, tests)) {
            const std::size_t m = ring.size();
            out.push_back(ring[(i + m - 1) % m]);
            out.push_back(ring[i]);
            out.push_back(ring[(i + 1) % m]);
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
            if (i >= ring.size()) i = 0;
            misses = 0;
            continue;
        }
        i = (i + 1) % ring.size();
        if (++misses > ring.size()) {  // no ear: self-intersecting or degenerate remainder
            fan(ring, out);
            return true;
        }
    }
    out.push_back(ring[0]);
    out.push_back(ring[1]);
    out.push_back(ring[2]);
    return true;
}

} // namespace q3d::sim
