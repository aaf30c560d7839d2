// host_sim/mesh_io/text_check.cpp - refuse UTF-16, NUL bytes and invalid UTF-8 with the line they are on.
#include "mesh_io/text_check.hpp"

#include <cstdio>

#include "mesh_io/raw_mesh.hpp"

namespace q3d::sim {

namespace {

bool starts_with(std::string_view s, const char* prefix, std::size_t n) {
    return s.size() >= n && s.compare(0, n, std::string_view(prefix, n)) == 0;
}

// The length of the UTF-8 sequence at s[i], or 0 when it is not valid (overlong forms, surrogates and
// values past U+10FFFF included).
std::size_t utf8_length(std::string_view s, std::size_t i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c < 0x80) return 1;
    if (c >= 0xC2 && c <= 0xDF) n = 2;
    else if (c >= 0xE0 && c <= 0xEF) { n = 3; if (c == 0xE0) lo = 0xA0; if (c == 0xED) hi = 0x9F; }
    else if (c >= 0xF0 && c <= 0xF4) { n = 4; if (c == 0xF0) lo = 0x90; if (c == 0xF4) hi = 0x8F; }
    else return 0;
    if (i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        const unsigned b = static_cast<unsigned char>(s[i + k]);
        if (b < (k == 1 ? lo : 0x80u) || b > (k == 1 ? hi : 0xBFu)) return 0;
    }
    return n;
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
        const std::size_t n = utf8_length(data, i);
        if (n == 0) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "the text is not UTF-8 (byte 0x%02X); save it as UTF-8 or ASCII",
                          static_cast<unsigned>(static_cast<unsigned char>(c)));
            err = located(name, line, buf);
            return false;
        }
        i += n;
    }
    return true;
}

} // namespace q3d::sim
