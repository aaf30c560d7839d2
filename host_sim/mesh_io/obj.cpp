// host_sim/mesh_io/obj.cpp - the OBJ parser (see obj.hpp for what it accepts).
#include "mesh_io/obj.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "mesh_io/text_check.hpp"
#include "mesh_io/triangulate.hpp"

namespace q3d::sim {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Splits a line into whitespace-separated words without copying.
class words {
public:
    explicit words(std::string_view line) : s_(line) {}
    bool next(std::string_view& w) {
        while (i_ < s_.size() && is_space(s_[i_])) ++i_;
        if (i_ >= s_.size()) return false;
        const std::size_t b = i_;
        while (i_ < s_.size() && !is_space(s_[i_])) ++i_;
        w = s_.substr(b, i_ - b);
        return true;
    }

private:
    std::string_view s_;
    std::size_t i_ = 0;
};

bool to_double(std::string_view w, double& v) {
    if (!w.empty() && w[0] == '+') w.remove_prefix(1);
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    return r.ec == std::errc() && r.ptr == w.data() + w.size() && std::isfinite(v);
}

bool to_index(std::string_view w, long long& v) {
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    return !w.empty() && r.ec == std::errc() && r.ptr == w.data() + w.size();
}

struct parser {
    parser(const std::string& n, raw_mesh& o, std::vector<std::string>& w, std::string& e)
        : name(n), out(o), warnings(w), err(e) {}
    const std::string& name;
    raw_mesh& out;
    std::vector<std::string>& warnings;
    std::string& err;
    std::size_t line = 0;
    std::size_t texcoords = 0;
    bool any_normal_corner = false;
    bool warned_unknown = false, warned_short_face = false, warned_big_polygon = false;
    std::vector<std::uint32_t> face_pos;
    std::vector<std::int32_t> face_nrm;
    std::vector<std::uint32_t> local_tris;
    std::vector<raw_vec3> colors;  // per position; -1 where the file gave none
    std::size_t coloured = 0;

    bool fail(const std::string& reason) {
        err = located(name, line, reason);
        return false;
    }

    bool read_vec3(words& w, raw_vec3& v, const char* what) {
        std::string_view a, b, c;
        if (!w.next(a) || !w.next(b) || !w.next(c))
            return fail(std::string(what) + " needs three numbers");
        if (!to_double(a, v.x)) return fail(std::string(what) + ": '" + std::string(a) + "' is not a number");
        if (!to_double(b, v.y)) return fail(std::string(what) + ": '" + std::string(b) + "' is not a number");
        if (!to_double(c, v.z)) return fail(std::string(what) + ": '" + std::string(c) + "' is not a number");
        return true;
    }

    bool vertex(words& w) {
        if (out.positions.size() >= max_raw_vertices) return fail("more than " + std::to_string(max_raw_vertices) + " vertices");
        raw_vec3 v;
        if (!read_vec3(w, v, "v")) return false;
        // Extra values: a weight w (ignored) or vertex colours "r g b" (MeshLab, scanners), 0..1 or 0..255.
        double extra[4] = {0, 0, 0, 0};
        int extras = 0;
        for (std::string_view e; w.next(e); ++extras)
            if (!to_double(e, extra[extras < 4 ? extras : 3])) return fail("v: '" + std::string(e) + "' is not a number");
        out.positions.push_back(v);
        if (extras >= 3) {
            colors.push_back({extra[0], extra[1], extra[2]});
            ++coloured;
        } else {
            colors.push_back({-1, -1, -1});
        }
        return true;
    }

    // Vertex colours count only when every vertex has them; 0..255 values are scaled to 0..1.
    void finish_colors() {
        if (coloured == 0 || coloured != out.positions.size()) return;
        double top = 0;
        for (const raw_vec3& c : colors) top = std::max(top, std::max(c.x, std::max(c.y, c.z)));
        const double k = top > 1.0 ? 1.0 / 255.0 : 1.0;
        out.colors.reserve(colors.size());
        for (const raw_vec3& c : colors) out.colors.push_back({c.x * k, c.y * k, c.z * k});
    }

    bool normal(words& w) {
        if (out.normals.size() >= max_raw_vertices) return fail("more than " + std::to_string(max_raw_vertices) + " normals");
        raw_vec3 v;
        if (!read_vec3(w, v, "vn")) return false;
        out.normals.push_back(v);
        return true;
    }

    bool texcoord(words& w) {
        std::string_view u;
        double d = 0;
        if (!w.next(u)) return fail("vt needs at least one number");
        do {
            if (!to_double(u, d)) return fail("vt: '" + std::string(u) + "' is not a number");
        } while (w.next(u));
        ++texcoords;
        return true;
    }

    // An OBJ index (1-based, or negative: relative to the count so far) to 0-based; count is the number
    // defined so far (forward references are not allowed: every exporter writes vertices first).
    bool resolve(std::string_view text, std::size_t count, const char* what, std::size_t& idx) {
        long long v = 0;
        if (!to_index(text, v)) return fail(std::string("f: ") + what + " index '" + std::string(text) + "' is not an integer");
        if (v == 0) return fail(std::string("f: ") + what + " index 0 (OBJ indices start at 1)");
        const long long n = static_cast<long long>(count);
        const long long r = v > 0 ? v - 1 : n + v;
        if (r < 0 || r >= n)
            return fail(std::string("f: ") + what + " index " + std::to_string(v) + " out of range (" +
                        std::to_string(count) + " defined so far)");
        idx = static_cast<std::size_t>(r);
        return true;
    }

    bool corner(std::string_view c) {
        const std::size_t s1 = c.find('/');
        std::size_t vi = 0, ti = 0, ni = 0;
        if (!resolve(c.substr(0, s1), out.positions.size(), "vertex", vi)) return false;
        std::int32_t normal_index = -1;
        if (s1 != std::string_view::npos) {
            const std::string_view rest = c.substr(s1 + 1);
            const std::size_t s2 = rest.find('/');
            const std::string_view t = rest.substr(0, s2);
            if (!t.empty() && !resolve(t, texcoords, "texture", ti)) return false;
            if (s2 != std::string_view::npos) {
                const std::string_view nt = rest.substr(s2 + 1);
                if (nt.empty()) return fail("f: '" + std::string(c) + "' has an empty normal index");
                if (!resolve(nt, out.normals.size(), "normal", ni)) return false;
                normal_index = static_cast<std::int32_t>(ni);
            }
        }
        if (face_pos.size() >= max_raw_triangles) return fail("a face with more than " + std::to_string(max_raw_triangles) + " corners");
        face_pos.push_back(static_cast<std::uint32_t>(vi));
        face_nrm.push_back(normal_index);
        if (normal_index >= 0) any_normal_corner = true;
        return true;
    }

    bool face(words& w) {
        face_pos.clear();
        face_nrm.clear();
        std::string_view c;
        while (w.next(c))
            if (!corner(c)) return false;
        if (face_pos.size() < 3) {
            if (!warned_short_face)
                warnings.push_back(located(name, line, "a face with fewer than 3 corners was skipped (and any others)"));
            warned_short_face = true;
            return true;
        }
        local_tris.clear();
        if (!triangulate_polygon(out.positions, face_pos, local_tris) && !warned_big_polygon) {
            warnings.push_back(located(name, line, "a polygon of more than " + std::to_string(max_ear_clip_corners) +
                                                       " corners was fanned (assumed convex)"));
            warned_big_polygon = true;
        }
        if (out.triangles.size() / 3 + local_tris.size() / 3 > max_raw_triangles)
            return fail("more than " + std::to_string(max_raw_triangles) + " triangles");
        for (std::uint32_t k : local_tris) {
            out.triangles.push_back(face_pos[k]);
            out.corner_normals.push_back(face_nrm[k]);
        }
        return true;
    }

    bool statement(std::string_view text) {
        // A '#' starts a comment anywhere on a line (some exporters annotate statements).
        const std::size_t hash = text.find('#');
        if (hash != std::string_view::npos) text = text.substr(0, hash);
        words w(text);
        std::string_view key;
        if (!w.next(key)) return true;
        if (key == "v") return vertex(w);
        if (key == "vn") return normal(w);
        if (key == "vt") return texcoord(w);
        if (key == "f" || key == "fo") return face(w);
        static const char* const ignored[] = {"o", "g", "s", "mtllib", "usemtl", "l", "p", "vp", "mg", "maplib",
                                              "usemap", "cstype", "deg", "bmat", "step", "curv", "curv2", "surf",
                                              "parm", "trim", "hole", "scrv", "sp", "end", "con", "lod",
                                              "shadow_obj", "trace_obj", "ctech", "stech", "bevel", "c_interp",
                                              "d_interp", "call", "csh"};
        for (const char* k : ignored)
            if (key == k) return true;
        if (!warned_unknown)
            warnings.push_back(located(name, line, "unknown statement '" + std::string(key.substr(0, 40)) + "' ignored"));
        warned_unknown = true;
        return true;
    }
};

} // namespace

bool parse_obj(std::string_view text, const std::string& name, raw_mesh& out, std::vector<std::string>& warnings,
               std::string& err) {
    out = raw_mesh{};
    std::size_t start = 0;
    if (!check_text(text, name, start, err)) return false;
    // Classic Mac OS line ends (CR only): read them as LF.
    std::string lf;
    if (text.find('\r') != std::string_view::npos && text.find('\n') == std::string_view::npos) {
        lf.assign(text);
        for (char& c : lf)
            if (c == '\r') c = '\n';
        text = lf;
    }
    const bool blank = text.find_first_not_of(" \t\r\n", start) == std::string_view::npos;
    parser p(name, out, warnings, err);
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        ++p.line;
        std::string_view line = text.substr(start, end - start);
        // A backslash at the end of a line continues the statement on the next line.
        std::string joined;
        while (!line.empty() && (line.back() == '\\' || (line.size() >= 2 && line.back() == '\r' && line[line.size() - 2] == '\\')) &&
               end < text.size()) {
            joined.append(line.substr(0, line.find_last_of('\\')));
            joined.push_back(' ');
            start = end + 1;
            end = text.find('\n', start);
            if (end == std::string_view::npos) end = text.size();
            ++p.line;
            line = text.substr(start, end - start);
        }
        if (!joined.empty()) {
            joined.append(line);
            if (!p.statement(joined)) return false;
        } else if (!p.statement(line)) {
            return false;
        }
        start = end + 1;
    }
    if (out.triangles.empty()) {
        p.line = 0;
        return p.fail(blank ? std::string("the file is empty")
                            : "no faces (" + std::to_string(out.positions.size()) + " vertices, nothing to render)");
    }
    if (!p.any_normal_corner) out.corner_normals.clear();
    p.finish_colors();
    return true;
}

} // namespace q3d::sim
