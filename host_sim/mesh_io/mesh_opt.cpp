// host_sim/mesh_io/mesh_opt.cpp - see mesh_opt.hpp.
#include "mesh_io/mesh_opt.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <utility>

namespace q3d::sim {

namespace {

std::vector<float> positions_of(const host_mesh& m) {
    return std::vector<float>(m.positions.begin(), m.positions.end());
}

std::vector<std::uint32_t> wide(const std::vector<std::uint16_t>& v) { return {v.begin(), v.end()}; }

std::vector<std::uint16_t> narrow(const std::vector<std::uint32_t>& v) {
    std::vector<std::uint16_t> r(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) r[i] = static_cast<std::uint16_t>(v[i]);
    return r;
}

// Moves the vertices of `m` so that old vertex `order[i]` becomes vertex i (all three attributes);
// vertices not in `order` are removed.
void reorder_vertices(host_mesh& m, const std::vector<std::uint32_t>& order) {
    const auto pick = [&](auto& attr, std::size_t width) {
        if (attr.empty()) return;
        std::remove_reference_t<decltype(attr)> r(order.size() * width);
        for (std::size_t i = 0; i < order.size(); ++i)
            for (std::size_t k = 0; k < width; ++k) r[i * width + k] = attr[std::size_t(order[i]) * width + k];
        attr.swap(r);
    };
    pick(m.positions, 3);
    pick(m.normals, 3);
    pick(m.colors, 3);
}

// Renumbers vertices by first use in `indices` (appending to `order` those not yet in it).
void number_by_first_use(const std::vector<std::uint32_t>& indices, std::vector<std::uint32_t>& new_index,
                         std::vector<std::uint32_t>& order) {
    for (std::uint32_t v : indices)
        if (new_index[v] == ~0u) {
            new_index[v] = static_cast<std::uint32_t>(order.size());
            order.push_back(v);
        }
}

std::vector<std::uint32_t> renumbered(const std::vector<std::uint32_t>& indices,
                                      const std::vector<std::uint32_t>& new_index) {
    std::vector<std::uint32_t> r(indices.size());
    for (std::size_t i = 0; i < indices.size(); ++i) r[i] = new_index[indices[i]];
    return r;
}

} // namespace

std::vector<std::uint32_t> simplify_triangles(const std::vector<float>& xyz, const std::vector<std::uint32_t>& triangles,
                                              std::size_t max_triangles, double max_error, double& result_error) {
    std::vector<std::uint32_t> out(triangles.size());
    const std::size_t target = max_triangles == 0 ? 0 : std::min(max_triangles * 3, triangles.size());
    const float bound = max_error > 0 ? static_cast<float>(max_error) : 1.0f;  // 1: the whole extent, no bound
    float err = 0;
    const std::size_t n = meshopt_simplify(out.data(), triangles.data(), triangles.size(), xyz.data(), xyz.size() / 3,
                                           3 * sizeof(float), target, bound, 0, &err);
    out.resize(n);
    result_error = err;
    return out;
}

std::vector<std::uint16_t> simplified_indices(const host_mesh& in, std::size_t max_triangles, double max_error,
                                              double& result_error) {
    return narrow(simplify_triangles(positions_of(in), wide(in.indices), max_triangles, max_error, result_error));
}

void drop_unused_vertices(host_mesh& m) {
    std::vector<std::uint32_t> new_index(m.positions.size() / 3, ~0u), order;
    for (std::uint16_t v : m.indices)
        if (new_index[v] == ~0u) new_index[v] = 0;
    for (std::size_t v = 0; v < new_index.size(); ++v)
        if (new_index[v] == 0) {
            new_index[v] = static_cast<std::uint32_t>(order.size());
            order.push_back(static_cast<std::uint32_t>(v));
        }
    reorder_vertices(m, order);
    m.indices = narrow(renumbered(wide(m.indices), new_index));
}

void simplify_mesh(const host_mesh& in, std::size_t max_triangles, double max_error, host_mesh& out,
                   simplify_report& report) {
    report = simplify_report{};
    report.triangles_before = in.indices.size() / 3;
    report.vertices_before = in.positions.size() / 3;
    out = in;
    out.indices = simplified_indices(in, max_triangles, max_error, report.error);
    drop_unused_vertices(out);
    report.triangles_after = out.indices.size() / 3;
    report.vertices_after = out.positions.size() / 3;
}

void order_for_vertex_cache(host_mesh& m) {
    const std::size_t vcount = m.positions.size() / 3;
    std::vector<std::uint32_t> idx = wide(m.indices);
    meshopt_optimizeVertexCache(idx.data(), idx.data(), idx.size(), vcount);
    std::vector<std::uint32_t> new_index(vcount, ~0u), order;
    number_by_first_use(idx, new_index, order);
    for (std::uint32_t v = 0; v < vcount; ++v)  // unused vertices (none after fitting) keep their place at the end
        if (new_index[v] == ~0u) {
            new_index[v] = static_cast<std::uint32_t>(order.size());
            order.push_back(v);
        }
    reorder_vertices(m, order);
    m.indices = narrow(renumbered(idx, new_index));
}

lod_chain make_lods(const host_mesh& full, int levels) {
    lod_chain c;
    const std::vector<float> xyz = positions_of(full);
    std::vector<std::vector<std::uint32_t>> level{wide(full.indices)};
    c.error.push_back(0);
    for (int k = 1; k < levels; ++k) {
        double e = 0;
        const std::size_t quarter = std::max<std::size_t>(level.back().size() / 12, 1);  // indices / 3 / 4
        std::vector<std::uint32_t> next = simplify_triangles(xyz, level.back(), quarter, 0, e);
        if (next.empty()) {  // collapsed away (a closed surface with too few triangles): repeat the level
            next = level.back();
            e = 0;
        }
        level.push_back(std::move(next));
        c.error.push_back(std::max(e, c.error.back()));
    }
    const std::size_t vcount = full.positions.size() / 3;
    for (auto& l : level) meshopt_optimizeVertexCache(l.data(), l.data(), l.size(), vcount);
    // Coarsest first: each level's new vertices follow the ones its coarser levels already numbered.
    std::vector<std::uint32_t> new_index(vcount, ~0u), order;
    c.vertex_count.resize(level.size());
    for (std::size_t k = level.size(); k-- > 0;) {
        number_by_first_use(level[k], new_index, order);
        c.vertex_count[k] = static_cast<std::uint32_t>(order.size());
    }
    c.vertices = full;
    c.vertices.indices.clear();
    reorder_vertices(c.vertices, order);
    for (const auto& l : level) c.indices.push_back(narrow(renumbered(l, new_index)));
    return c;
}

host_mesh lod_level(const lod_chain& c, std::size_t k, bool all_vertices) {
    host_mesh m = c.vertices;
    const std::size_t n = all_vertices ? m.positions.size() / 3 : c.vertex_count[k];
    m.positions.resize(n * 3);
    if (!m.normals.empty()) m.normals.resize(n * 3);
    if (!m.colors.empty()) m.colors.resize(n * 3);
    m.indices = c.indices[k];
    return m;
}

} // namespace q3d::sim
