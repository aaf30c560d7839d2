// host_sim/mesh_io/text_check.cpp - refuse UTF-16/32 and NUL bytes with the line they are on.
#include "mesh_io/text_check.hpp"

#include "mesh_io/raw_mesh.hpp"

namespace q3d::sim {

namespace {

bool starts_with(std::string_view s, const char* prefix, std::size_t n) {
    return s.size() >= n && s.compare(0, n, std::string_view(prefix, n)) == 0;
}

} // namespace

bool check_text(std::string_view data, const std::string& name, std::size_t& body_offset, std::string& err) {
    body_offset = 0;
    if (starts_with(data, "\xFF\xFE\x00\x00", 4) || starts_with(data, "\x00\x00\xFE\xFF", 4)) {
        err = located(name, 1, "the text is UTF-32 (byte-order mark); save it as UTF-8 or ASCII");
        return false;
    }
    if (starts_with(data, "\xFF\xFE", 2) || starts_with(data, "\xFE\xFF", 2)) {
        err = located(name, 1, "the text is UTF-16 (byte-order mark); save it as UTF-8 or ASCII");
        return false;
    }
    if (starts_with(data, "\xEF\xBB\xBF", 3)) body_offset = 3;
    std::size_t line = 1;
    for (std::size_t i = body_offset; i < data.size();) {
        const char c = data[i];
        if (c == '\n') ++line;
        if (c == '\0') {
            err = located(name, line, "NUL byte in the text (UTF-16 without a byte-order mark, or not a text file)");
            return false;
        }
        ++i;
    }
    return true;
}

} // namespace q3d::sim
