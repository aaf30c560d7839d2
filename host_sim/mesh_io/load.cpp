// host_sim/mesh_io/load.cpp - read a mesh file (size-capped), pick its parser, fit it.
#include "mesh_io/load.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "mesh_io/assimp_read.hpp"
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

// A '.' in the last path component, not at its start.
bool has_extension(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::size_t dot = path.find_last_of('.');
    const std::size_t start = slash == std::string::npos ? 0 : slash + 1;
    return dot != std::string::npos && dot > start;
}

// The file's size, or true + err when it cannot be opened, is not a file or is over the cap.
bool file_too_large(const std::string& path, std::size_t& bytes, std::string& err) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) {
        err = path + ": cannot open (" + std::strerror(errno) + ")";
        return true;
    }
    const bool seek = std::fseek(f, 0, SEEK_END) == 0;
    const long size = seek ? std::ftell(f) : -1;
    std::fclose(f);
    if (size < 0) {
        err = path + ": read error (is it a directory?)";
        return true;
    }
    bytes = std::size_t(size);
    if (bytes > max_mesh_file_bytes) {
        err = path + ": larger than the " + std::to_string(max_mesh_file_bytes >> 20) + " MiB q3d-sim reads";
        return true;
    }
    return false;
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
    if (has_extension(path) || !head.empty()) return mesh_format::assimp;
    return mesh_format::unknown;
}

bool parse_mesh(std::string_view data, mesh_format format, const std::string& name, raw_mesh& out,
                std::vector<std::string>& warnings, std::string& err) {
    switch (format) {
    case mesh_format::obj: return parse_obj(data, name, out, warnings, err);
    case mesh_format::stl: return parse_stl(data, name, out, warnings, err);
    case mesh_format::assimp: return parse_with_assimp(data, name, mesh_selection::all, out, warnings, err);
    case mesh_format::unknown: break;
    }
    err = located(name, 0, data.empty() ? "the file is empty" : "not a mesh file q3d-sim recognises");
    return false;
}

bool load_mesh_data(std::string_view data, mesh_format format, const std::string& name, host_mesh& out,
                    std::vector<std::string>& warnings, std::string& err) {
    return load_mesh_data(data, format, name, mesh_load_options{}, out, warnings, err);
}

bool load_mesh_data(std::string_view data, mesh_format format, const std::string& name,
                    const mesh_load_options& options, host_mesh& out, std::vector<std::string>& warnings,
                    std::string& err) {
    raw_mesh raw;
    if (format == mesh_format::unknown) format = detect_mesh_format(name, data.substr(0, 512));
    if (options.loader == mesh_loader::assimp && format != mesh_format::unknown) format = mesh_format::assimp;
    const bool parsed = format == mesh_format::assimp
                            ? parse_with_assimp(data, name, options.meshes, raw, warnings, err)
                            : parse_mesh(data, format, name, raw, warnings, err);
    return parsed && fit_mesh(raw, name, out, warnings, err, options.crease_degrees);
}

bool load_mesh(const std::string& path, host_mesh& out, std::vector<std::string>& warnings, std::string& err) {
    return load_mesh(path, mesh_load_options{}, out, warnings, err);
}

bool load_mesh(const std::string& path, const mesh_load_options& options, host_mesh& out,
               std::vector<std::string>& warnings, std::string& err) {
    const bool builtin = options.loader == mesh_loader::automatic &&
                         (ends_with_ci(path, ".obj") || ends_with_ci(path, ".stl") || !has_extension(path));
    if (!builtin) {  // assimp opens the file itself, so a .gltf finds the buffers beside it
        raw_mesh raw;
        std::size_t bytes = 0;
        if (file_too_large(path, bytes, err)) return false;
        return read_with_assimp(path, options.meshes, raw, warnings, err, bytes) &&
               fit_mesh(raw, path, out, warnings, err, options.crease_degrees);
    }
    std::string data;
    if (!read_file(path, data, err)) return false;
    return load_mesh_data(data, detect_mesh_format(path, std::string_view(data).substr(0, 512)), path, options, out,
                          warnings, err);
}

} // namespace q3d::sim
