// host_sim/mesh_io/stl.cpp - binary and ASCII STL (see stl.hpp for the detection rule).
#include "mesh_io/stl.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

#include "mesh_io/text_check.hpp"
#include "mesh_io/weld.hpp"

namespace q3d::sim {

namespace {

constexpr std::size_t header_bytes = 84, facet_bytes = 50;

std::uint32_t read_u32(const char* p) {
    const auto* b = reinterpret_cast<const unsigned char*>(p);
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

double read_f32(const char* p) {
    const std::uint32_t u = read_u32(p);  // little-endian IEEE single, whatever the host order
    float f = 0;
    std::memcpy(&f, &u, sizeof f);
    return static_cast<double>(f);
}

bool starts_with_solid(std::string_view d) {
    std::size_t i = d.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // a UTF-8 byte-order mark
    while (i < d.size() && (d[i] == ' ' || d[i] == '\t' || d[i] == '\r' || d[i] == '\n')) ++i;
    if (d.size() - i < 5) return false;
    for (std::size_t k = 0; k < 5; ++k)
        if ((d[i + k] | 0x20) != "solid"[k]) return false;
    return true;
}

bool parse_binary(std::string_view d, const std::string& name, raw_mesh& out, std::vector<std::string>& warnings,
                  std::string& err) {
    if (d.size() < header_bytes) {
        err = located(name, 0, "too short for a binary STL (" + std::to_string(d.size()) + " bytes; the header alone is 84)");
        return false;
    }
    std::uint64_t n = read_u32(d.data() + 80);
    const std::uint64_t body = d.size() - header_bytes;
    if (n == 0 && body >= facet_bytes && body % facet_bytes == 0) {  // streaming exporters leave the count 0
        n = body / facet_bytes;
        warnings.push_back(located(name, 0, "the header's triangle count is 0 but the file holds " + std::to_string(n) +
                                                " triangles; loaded them"));
    }
    const std::uint64_t need = header_bytes + n * facet_bytes;
    if (need > d.size()) {
        err = located(name, 0, "truncated binary STL: the header says " + std::to_string(n) + " triangles (" +
                                   std::to_string(need) + " bytes), the file has " + std::to_string(d.size()) + " bytes");
        return false;
    }
    if (n == 0) {
        err = located(name, 0, "binary STL with no triangles");
        return false;
    }
    if (n > max_raw_triangles) {
        err = located(name, 0, "binary STL with " + std::to_string(n) + " triangles, more than the " +
                                   std::to_string(max_raw_triangles) + " q3d-sim loads");
        return false;
    }
    if (need < d.size())
        warnings.push_back(located(name, 0, std::to_string(d.size() - need) + " bytes after the last triangle ignored"));
    out.triangles.reserve(static_cast<std::size_t>(n) * 3);
    vertex_welder weld(out.positions);
    for (std::uint64_t t = 0; t < n; ++t) {
        const char* f = d.data() + header_bytes + t * facet_bytes + 12;  // skip the facet normal
        for (int c = 0; c < 3; ++c) {
            const raw_vec3 p{read_f32(f + 12 * c), read_f32(f + 12 * c + 4), read_f32(f + 12 * c + 8)};
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                err = located(name, 0, "triangle " + std::to_string(t + 1) + ": a coordinate is not a finite number");
                return false;
            }
            out.triangles.push_back(weld.add(p));
        }
    }
    return true;
}

// ASCII STL: a stream of words with line numbers.
struct ascii_reader {
    std::string_view d;
    std::size_t i = 0, line = 1;
    std::string_view word;

    bool next() {
        while (i < d.size() && (d[i] == ' ' || d[i] == '\t' || d[i] == '\r' || d[i] == '\n' || d[i] == '\f')) {
            if (d[i] == '\n') ++line;
            ++i;
        }
        if (i >= d.size()) return false;
        const std::size_t b = i;
        while (i < d.size() && !(d[i] == ' ' || d[i] == '\t' || d[i] == '\r' || d[i] == '\n' || d[i] == '\f')) ++i;
        word = d.substr(b, i - b);
        return true;
    }
    // Skip the rest of the current line (solid/endsolid names may hold spaces).
    void skip_line() {
        while (i < d.size() && d[i] != '\n') ++i;
    }
    bool is(const char* kw) const {
        const std::size_t n = std::strlen(kw);
        if (word.size() != n) return false;
        for (std::size_t k = 0; k < n; ++k)
            if ((word[k] | 0x20) != kw[k]) return false;
        return true;
    }
};

bool parse_ascii(std::string_view d, const std::string& name, raw_mesh& out, std::string& err) {
    std::size_t start = 0;
    if (!check_text(d, name, start, err)) return false;
    ascii_reader r{d.substr(start), 0, 1, {}};
    auto fail = [&](const std::string& why) {
        err = located(name, r.line, why);
        return false;
    };
    auto expect = [&](const char* kw) {
        if (!r.next()) return fail(std::string("unexpected end of file, expected '") + kw + "'");
        if (!r.is(kw)) return fail(std::string("expected '") + kw + "', found '" + std::string(r.word.substr(0, 40)) + "'");
        return true;
    };
    auto number = [&](double& v) {
        if (!r.next()) return fail("unexpected end of file in a number field");
        std::string_view w = r.word;
        if (!w.empty() && w[0] == '+') w.remove_prefix(1);
        const auto res = std::from_chars(w.data(), w.data() + w.size(), v);
        if (res.ec != std::errc() || res.ptr != w.data() + w.size() || !std::isfinite(v))
            return fail("'" + std::string(r.word.substr(0, 40)) + "' is not a number");
        return true;
    };
    vertex_welder weld(out.positions);
    std::vector<std::uint32_t> loop;
    bool in_solid = false;
    while (r.next()) {
        if (r.is("solid")) {
            if (in_solid) return fail("'solid' inside a solid (missing 'endsolid')");
            in_solid = true;
            r.skip_line();
            continue;
        }
        if (r.is("endsolid")) {
            if (!in_solid) return fail("'endsolid' without 'solid'");
            in_solid = false;
            r.skip_line();
            continue;
        }
        if (!r.is("facet")) return fail("expected 'facet', found '" + std::string(r.word.substr(0, 40)) + "'");
        if (!in_solid) return fail("'facet' outside a solid");
        double ignored = 0;
        if (!expect("normal") || !number(ignored) || !number(ignored) || !number(ignored)) return false;
        if (!expect("outer") || !expect("loop")) return false;
        loop.clear();
        bool more = false;
        while ((more = r.next()) && r.is("vertex")) {
            raw_vec3 p;
            if (!number(p.x) || !number(p.y) || !number(p.z)) return false;
            if (out.positions.size() >= max_raw_vertices) return fail("too many vertices");
            loop.push_back(weld.add(p));
        }
        if (!more) return fail("unexpected end of file inside a facet");
        if (!r.is("endloop")) return fail("expected 'vertex' or 'endloop', found '" + std::string(r.word.substr(0, 40)) + "'");
        if (loop.size() < 3) return fail("a facet needs 3 vertices, this one has " + std::to_string(loop.size()));
        if (!expect("endfacet")) return false;
        for (std::size_t k = 1; k + 1 < loop.size(); ++k) {  // a fan if an exporter wrote polygons
            if (out.triangles.size() / 3 >= max_raw_triangles) return fail("too many triangles");
            out.triangles.push_back(loop[0]);
            out.triangles.push_back(loop[k]);
            out.triangles.push_back(loop[k + 1]);
        }
    }
    if (in_solid && out.triangles.empty()) return fail("unexpected end of file, expected 'endsolid'");
    if (out.triangles.empty()) {
        err = located(name, 0, "ASCII STL with no facets");
        return false;
    }
    return true;
}

// The one strong sign of a binary STL: the size its header's count implies.
bool exact_binary_size(std::string_view d) {
    return d.size() >= header_bytes && header_bytes + std::uint64_t(read_u32(d.data() + 80)) * facet_bytes == d.size();
}

// Without the NUL bytes some tools append to a text file.
std::string_view without_trailing_nuls(std::string_view d) {
    while (!d.empty() && d.back() == '\0') d.remove_suffix(1);
    return d;
}

} // namespace

bool is_binary_stl(std::string_view d) {
    if (exact_binary_size(d)) return true;
    if (!starts_with_solid(d)) return true;
    d = without_trailing_nuls(d);
    // "solid" but not text: binary with a header that happens to start so.
    const std::size_t probe = d.size() < 512 ? d.size() : 512;
    return std::memchr(d.data(), '\0', probe) != nullptr;
}

bool parse_stl(std::string_view data, const std::string& name, raw_mesh& out, std::vector<std::string>& warnings,
               std::string& err) {
    out = raw_mesh{};
    if (data.empty() || data.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        err = located(name, 0, "the file is empty");
        return false;
    }
    if (!exact_binary_size(data) && data.size() >= 2 && ((data[0] == '\xFF' && data[1] == '\xFE') || (data[0] == '\xFE' && data[1] == '\xFF'))) {
        err = located(name, 1, "the text is UTF-16 (byte-order mark); save it as UTF-8 or ASCII");
        return false;
    }
    if (is_binary_stl(data)) return parse_binary(data, name, out, warnings, err);
    return parse_ascii(without_trailing_nuls(data), name, out, err);
}

} // namespace q3d::sim
