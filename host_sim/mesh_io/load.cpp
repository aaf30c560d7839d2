// host_sim/mesh_io/load.cpp - read a mesh file (size-capped), pick its parser, fit it.
#include "mesh_io/load.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "mesh_io/fit.hpp"
#include "mesh_io/obj.hpp"
#include "mesh_io/stl.hpp"

namespace q3d::sim {

namespace {

bool ends_with_ci(const std::string& s, const char* suffix) {
    const std::size_t n = std::strlen(suffix);
    if (s.size() < n) return false;
    for (std::size_t i = 0; i < n; ++i)
        if ((s[s.size() - n + i] | 0x20) != suffix[i]) return false;
    return true;
}

bool read_file(const std::string& path, std::string& data, std::string& err) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) {
        err = path + ": cannot open (" + std::strerror(errno) + ")";
        return false;
    }
    data.clear();
    char buf[1 << 16];
    for (;;) {
        const std::size_t n = std::fread(buf, 1, sizeof buf, f);
        if (n == 0) break;
        if (data.size() + n > max_mesh_file_bytes) {
            std::fclose(f);
            err = path + ": larger than the " + std::to_string(max_mesh_file_bytes >> 20) + " MiB q3d-sim reads";
            return false;
        }
        data.append(buf, n);
    }
    const bool bad = std::ferror(f) != 0;
    std::fclose(f);
    if (bad) err = path + ": read error (is it a directory?)";
    return !bad;
}

} // namespace

mesh_format detect_mesh_format(const std::string& path, std::string_view head) {
    if (ends_with_ci(path, ".obj")) return mesh_format::obj;
    if (ends_with_ci(path, ".stl")) return mesh_format::stl;
    // By content: STL starts with "solid" or is binary; OBJ text starts with statements or comments.
    std::size_t i = 0;
    while (i < head.size() && (head[i] == ' ' || head[i] == '\t' || head[i] == '\r' || head[i] == '\n')) ++i;
    const std::string_view rest = head.substr(i);
    if (rest.substr(0, 5) == "solid") return mesh_format::stl;
    for (const char* k : {"#", "v ", "vn ", "vt ", "o ", "g ", "f ", "mtllib", "usemtl", "s "})
        if (rest.substr(0, std::strlen(k)) == k) return mesh_format::obj;
    if (head.size() >= 84) return mesh_format::stl;
    return mesh_format::unknown;
}

bool parse_mesh(std::string_view data, mesh_format format, const std::string& name, raw_mesh& out,
                std::vector<std::string>& warnings, std::string& err) {
    switch (format) {
    case mesh_format::obj: return parse_obj(data, name, out, warnings, err);
    case mesh_format::stl: return parse_stl(data, name, out, warnings, err);
    case mesh_format::unknown: break;
    }
    err = located(name, 0, data.empty() ? "the file is empty" : "not an OBJ or STL file (name it .obj or .stl)");
    return false;
}

bool load_mesh_data(std::string_view data, mesh_format format, const std::string& name, host_mesh& out,
                    std::vector<std::string>& warnings, std::string& err) {
    raw_mesh raw;
    if (format == mesh_format::unknown) format = detect_mesh_format(name, data.substr(0, 512));
    if (!parse_mesh(data, format, name, raw, warnings, err)) return false;
    return fit_mesh(raw, name, out, warnings, err);
}

bool load_mesh(const std::string& path, host_mesh& out, std::vector<std::string>& warnings, std::string& err) {
    std::string data;
    if (!read_file(path, data, err)) return false;
    return load_mesh_data(data, detect_mesh_format(path, std::string_view(data).substr(0, 512)), path, out, warnings,
                          err);
}

} // namespace q3d::sim
