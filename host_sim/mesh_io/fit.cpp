// host_sim/mesh_io/fit.cpp - fit a raw mesh into q2_14 with 16-bit indices (see fit.hpp for the steps).
#include "mesh_io/fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_map>

#include "mesh_io/mesh_opt.hpp"
#include "mesh_io/normals.hpp"
#include "mesh_io/weld.hpp"

namespace q3d::sim {

namespace {

// A fitted vertex: q2_14 position and (when the file had normals) q2_14 normal.
struct qvertex {
    std::int16_t p[3];
    std::int16_t n[3];
    std::uint8_t c[3];
    bool operator==(const qvertex& o) const {
        return p[0] == o.p[0] && p[1] == o.p[1] && p[2] == o.p[2] && n[0] == o.n[0] && n[1] == o.n[1] &&
               n[2] == o.n[2] && c[0] == o.c[0] && c[1] == o.c[1] && c[2] == o.c[2];
    }
};

struct qvertex_hash {
    std::size_t operator()(const qvertex& v) const {
        std::uint64_t h = 0xcbf29ce484222325ull;
        for (std::int16_t c : {v.p[0], v.p[1], v.p[2], v.n[0], v.n[1], v.n[2]})
            h = (h ^ static_cast<std::uint16_t>(c)) * 0x100000001b3ull;
        for (std::uint8_t c : v.c) h = (h ^ c) * 0x100000001b3ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

// A 0..1 colour channel to 0..255, rounded to nearest, clamped.
std::uint8_t to_channel(double v) {
    const double r = std::round(v * 255.0);
    return static_cast<std::uint8_t>(r < 0 ? 0 : (r > 255 ? 255 : r));
}

std::int16_t clamp_unit(double r) {
    return static_cast<std::int16_t>(r > 16384 ? 16384 : (r < -16384 ? -16384 : r));
}

// The vertices of `in` that triangles use, each a (position, normal) pair; `corner` maps corners to them.
struct used_vertices {
    std::vector<std::uint32_t> pos;      // index into in.positions
    std::vector<std::int32_t> nrm;       // index into in.normals, or -1
    std::vector<std::uint32_t> corner;   // per triangle corner: index into pos / nrm
};

used_vertices collect(const raw_mesh& in, bool file_normals) {
    used_vertices u;
    std::unordered_map<std::uint64_t, std::uint32_t> seen;
    u.corner.reserve(in.triangles.size());
    for (std::size_t i = 0; i < in.triangles.size(); ++i) {
        const std::int32_t n = file_normals ? in.corner_normals[i] : -1;
        const std::uint64_t key = (std::uint64_t(in.triangles[i]) << 32) | std::uint32_t(n + 1);
        auto [it, fresh] = seen.try_emplace(key, static_cast<std::uint32_t>(u.pos.size()));
        if (fresh) {
            u.pos.push_back(in.triangles[i]);
            u.nrm.push_back(n);
        }
        u.corner.push_back(it->second);
    }
    return u;
}

// Quantise onto a grid of `step` raw units and weld; returns the host vertex of each used vertex.
std::vector<std::uint32_t> weld_on_grid(const std::vector<qvertex>& fine, int step, std::vector<qvertex>& out) {
    std::unordered_map<qvertex, std::uint32_t, qvertex_hash> index;
    std::vector<std::uint32_t> map(fine.size());
    out.clear();
    for (std::size_t i = 0; i < fine.size(); ++i) {
        qvertex v = fine[i];
        if (step > 1)
            for (auto& c : v.p) c = clamp_unit(std::round(double(c) / step) * step);
        auto [it, fresh] = index.try_emplace(v, static_cast<std::uint32_t>(out.size()));
        if (fresh) out.push_back(v);
        map[i] = it->second;
    }
    return map;
}

// How many distinct file positions rounding to q2_14 merged (exact duplicates in the file do not count:
// they lose nothing).
std::size_t merged_by_rounding(const raw_mesh& in, const used_vertices& u, const std::vector<qvertex>& fine) {
    std::vector<raw_vec3> exact;
    vertex_welder distinct(exact);
    std::unordered_map<std::uint64_t, char> grid;
    for (std::size_t i = 0; i < u.pos.size(); ++i) {
        distinct.add(in.positions[u.pos[i]]);
        const qvertex& q = fine[i];
        const std::uint64_t key = std::uint64_t(std::uint16_t(q.p[0])) | std::uint64_t(std::uint16_t(q.p[1])) << 16 |
                                  std::uint64_t(std::uint16_t(q.p[2])) << 32;
        grid.emplace(key, 0);
    }
    return exact.size() - grid.size();
}

// A number for a message: 6 significant digits (std::to_string of 1e308 prints 309 digits).
std::string short_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// The triangles of the used corners after welding by `map`; those that lose a corner are counted in
// `dropped`.
std::vector<std::uint32_t> triangles_of(const std::vector<std::uint32_t>& corner, const std::vector<std::uint32_t>& map,
                                        std::size_t& dropped) {
    std::vector<std::uint32_t> tris;
    dropped = 0;
    for (std::size_t t = 0; t + 2 < corner.size(); t += 3) {
        const std::uint32_t a = map[corner[t]], b = map[corner[t + 1]], d = map[corner[t + 2]];
        if (a == b || b == d || a == d) {
            ++dropped;
            continue;
        }
        tris.insert(tris.end(), {a, b, d});
    }
    return tris;
}

// Simplifies (mesh_opt.hpp) until the used vertices fit 16-bit indices, then keeps only those: each
// round aims at the triangle count the last round's vertices-per-triangle ratio says fits, with 5 %
// spare. Returns the simplifier's error; `verts` stays above the budget when the simplifier stalls.
double simplify_into_budget(std::vector<qvertex>& verts, std::vector<std::uint32_t>& tris) {
    std::vector<float> xyz(verts.size() * 3);
    for (std::size_t i = 0; i < verts.size(); ++i)
        for (int k = 0; k < 3; ++k) xyz[i * 3 + std::size_t(k)] = verts[i].p[k];
    double error = 0;
    std::vector<std::uint32_t> kept = tris;
    std::size_t used = verts.size();
    for (int round = 0; round < 8 && used > max_mesh_vertices; ++round) {
        const double ratio = double(kept.size() / 3) / double(used);
        const std::size_t target = static_cast<std::size_t>(double(max_mesh_vertices) * 0.95 * ratio);
        const std::size_t before = kept.size();
        kept = simplify_triangles(xyz, kept, std::max<std::size_t>(target, 1), 0, error);
        std::vector<char> seen(verts.size(), 0);
        used = 0;
        for (std::uint32_t v : kept) used += seen[v] ? 0 : (seen[v] = 1);
        if (kept.size() == before) break;
    }
    if (used > max_mesh_vertices) return error;
    std::vector<std::uint32_t> new_index(verts.size(), ~0u);
    std::vector<qvertex> compact;
    for (std::uint32_t& v : kept) {
        if (new_index[v] == ~0u) {
            new_index[v] = static_cast<std::uint32_t>(compact.size());
            compact.push_back(verts[v]);
        }
        v = new_index[v];
    }
    verts.swap(compact);
    tris.swap(kept);
    return error;
}

} // namespace

bool fit_mesh(const raw_mesh& in, const std::string& name, host_mesh& out, std::vector<std::string>& warnings,
              std::string& err, double crease_degrees) {
    out = host_mesh{};
    bool file_normals = !in.corner_normals.empty() && in.corner_normals.size() == in.triangles.size();
    for (std::size_t i = 0; file_normals && i < in.corner_normals.size(); ++i) {
        const std::int32_t n = in.corner_normals[i];
        if (n < 0) {
            file_normals = false;
        } else {
            const raw_vec3& v = in.normals[std::size_t(n)];
            if (!(std::hypot(v.x, v.y, v.z) > 0.0)) file_normals = false;
        }
    }
    if (!in.corner_normals.empty() && !file_normals)
        warnings.push_back(name + ": some corners have no (or a zero) normal; all normals were computed from the geometry");
    const used_vertices u = collect(in, file_normals);
    bool colours = !in.colors.empty() && in.colors.size() == in.positions.size();
    if (u.pos.empty()) {
        err = located(name, 0, "no triangles");
        return false;
    }

    raw_vec3 lo = in.positions[u.pos[0]], hi = lo;
    for (std::uint32_t i : u.pos) {
        const raw_vec3& p = in.positions[i];
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const raw_vec3 c = {lo.x / 2 + hi.x / 2, lo.y / 2 + hi.y / 2, lo.z / 2 + hi.z / 2};
    const double half = std::max(hi.x / 2 - lo.x / 2, std::max(hi.y / 2 - lo.y / 2, hi.z / 2 - lo.z / 2));
    if (!(half > 0) || !std::isfinite(half)) {
        err = located(name, 0, half > 0 ? "coordinates too large to fit" : "all vertices are at one point: nothing to render");
        return false;
    }

    std::vector<qvertex> fine(u.pos.size());
    for (std::size_t i = 0; i < u.pos.size(); ++i) {
        const raw_vec3& p = in.positions[u.pos[i]];
        qvertex& q = fine[i];
        q.p[0] = clamp_unit(std::round((p.x - c.x) / half * 16384.0));
        q.p[1] = clamp_unit(std::round((p.y - c.y) / half * 16384.0));
        q.p[2] = clamp_unit(std::round((p.z - c.z) / half * 16384.0));
        q.n[0] = q.n[1] = q.n[2] = 0;
        q.c[0] = q.c[1] = q.c[2] = 0;
        if (colours) {
            const raw_vec3& col = in.colors[u.pos[i]];
            q.c[0] = to_channel(col.x);
            q.c[1] = to_channel(col.y);
            q.c[2] = to_channel(col.z);
        }
        if (u.nrm[i] >= 0) {
            const raw_vec3& n = in.normals[std::size_t(u.nrm[i])];
            const double len = std::hypot(n.x, n.y, n.z);  // no overflow of the squares (1e154 and beyond)
            q.n[0] = clamp_unit(std::round(n.x / len * 16384.0));
            q.n[1] = clamp_unit(std::round(n.y / len * 16384.0));
            q.n[2] = clamp_unit(std::round(n.z / len * 16384.0));
        }
    }

    std::vector<qvertex> verts;
    int step = 1;
    std::vector<std::uint32_t> map = weld_on_grid(fine, step, verts);
    const std::size_t before_reduction = verts.size();
    std::size_t dropped = 0;
    std::vector<std::uint32_t> tris = triangles_of(u.corner, map, dropped);
    double simplifier_error = -1;  // >= 0: the simplifier reduced the mesh to the 16-bit budget
    if (verts.size() > max_mesh_vertices) simplifier_error = simplify_into_budget(verts, tris);
    if (verts.size() > max_mesh_vertices) {  // the simplifier could not: vertex clustering
        simplifier_error = -1;
        while (verts.size() > max_mesh_vertices && step < 16384) {
            step *= 2;
            map = weld_on_grid(fine, step, verts);
        }
        if (verts.size() > max_mesh_vertices) {  // distinct file normals or colours kept the count up: drop them
            for (qvertex& q : fine) q.n[0] = q.n[1] = q.n[2] = q.c[0] = q.c[1] = q.c[2] = 0;
            file_normals = colours = false;
            warnings.push_back(name + ": the file's normals and colours were dropped to reduce the vertex count; "
                                      "normals computed");
            for (step = 1, map = weld_on_grid(fine, step, verts); verts.size() > max_mesh_vertices && step < 16384;)
                map = weld_on_grid(fine, step *= 2, verts);
        }
        tris = triangles_of(u.corner, map, dropped);
    }
    for (std::uint32_t k : tris) out.indices.push_back(static_cast<std::uint16_t>(k));
    if (out.indices.empty()) {
        err = located(name, 0, "every triangle collapsed to a line or point when fitted into 16 bits");
        return false;
    }
    for (const qvertex& v : verts) out.positions.insert(out.positions.end(), {v.p[0], v.p[1], v.p[2]});
    if (colours)
        for (const qvertex& v : verts) out.colors.insert(out.colors.end(), {v.c[0], v.c[1], v.c[2]});
    if (file_normals)
        for (const qvertex& v : verts) out.normals.insert(out.normals.end(), {v.n[0], v.n[1], v.n[2]});
    else if (!(crease_degrees > 0 && compute_creased_normals(out, crease_degrees, max_mesh_vertices))) {
        if (crease_degrees > 0)
            warnings.push_back(name + ": the crease angle would need more than " + std::to_string(max_mesh_vertices) +
                               " vertices; the normals are smooth everywhere");
        compute_normals(out);
    }

    if (simplifier_error >= 0)
        warnings.push_back(name + ": " + std::to_string(before_reduction) + " vertices exceed the " +
                           std::to_string(max_mesh_vertices) + " that 16-bit indices reach; simplified to " +
                           std::to_string(verts.size()) + " vertices and " + std::to_string(out.indices.size() / 3) +
                           " triangles (error " + short_number(simplifier_error * 100) + " % of the model's size)");
    else if (step > 1)
        warnings.push_back(name + ": " + std::to_string(before_reduction) + " vertices exceed the " +
                           std::to_string(max_mesh_vertices) + " that 16-bit indices reach; vertices were clustered on a grid of " +
                           std::to_string(step) + "/16384 of the model's half-size, leaving " + std::to_string(verts.size()) +
                           " vertices and " + std::to_string(out.indices.size() / 3) + " triangles");
    else if (const std::size_t lost = merged_by_rounding(in, u, fine); lost > 0)
        warnings.push_back(name + ": " + std::to_string(lost) +
                           " distinct vertices fell on shared points of the q2_14 grid (features smaller than 1/16384 "
                           "of the model's half-size) and were merged; " +
                           std::to_string(dropped) + " triangles collapsed and were dropped");
    else if (dropped > 0)
        warnings.push_back(name + ": " + std::to_string(dropped) + " degenerate triangles (repeated corners) dropped");

    // The render never uses the scale (framing.hpp); only meshc stores it, so it reports this note.
    const double scale_raw = std::round(half * 65536.0);
    out.scale_note.clear();
    if (scale_raw > 2147483647.0) {
        out.scale = q16_16::max();
        out.scale_note = name + ": the model's half-size " + short_number(half) +
                         " exceeds q16_16 (32767); its scale saturates (the shape is kept)";
    } else if (scale_raw < 1) {
        out.scale = q16_16::epsilon();
        out.scale_note = name + ": the model's half-size " + short_number(half) +
                         " is below q16_16's step (1/65536); its scale is rounded up (the shape is kept)";
    } else {
        out.scale = q16_16::from_raw(static_cast<std::int32_t>(scale_raw));
        if (std::fabs(scale_raw - half * 65536.0) > half * 65536.0 / 256)
            out.scale_note = name + ": the model's half-size " + short_number(half) + " is stored as " +
                             short_number(scale_raw / 65536.0) + " in q16_16 (more than 0.4 % off)";
    }
    return true;
}

} // namespace q3d::sim
