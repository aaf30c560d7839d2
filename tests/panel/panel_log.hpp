// tests/panel/panel_log.hpp - recording_bus logs as the text a logic analyser trace would read as,
// one line per command with its parameters (pixel data summarised by length and FNV-1a hash).
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "q3d/ports/mock/recording_bus.hpp"

namespace q3d::test {

inline std::string log_text(const std::uint16_t* log, std::size_t n) {
    std::string out;
    std::size_t i = 0;
    char buf[64];
    while (i < n) {
        const std::uint16_t e = log[i];
        const unsigned kind = e & 0xF000u;
        if (kind == 0x1000u) {
            std::snprintf(buf, sizeof buf, "C %02X", e & 0xFFu);
            out += buf;
            const bool pixels = (e & 0xFFu) == 0x2C;
            ++i;
            std::size_t start = i;
            std::uint32_t h = 2166136261u;
            while (i < n && (log[i] & 0xF000u) == 0) {
                if (!pixels) {
                    std::snprintf(buf, sizeof buf, " %02X", log[i] & 0xFFu);
                    out += buf;
                }
                h = (h ^ (log[i] & 0xFFu)) * 16777619u;
                ++i;
            }
            if (pixels && i > start) {
                std::snprintf(buf, sizeof buf, " [%zu bytes fnv %08X]", i - start, static_cast<unsigned>(h));
                out += buf;
            }
            out += "\n";
            continue;
        }
        if (kind == 0x0000u) std::snprintf(buf, sizeof buf, "D %02X (orphan)\n", e & 0xFFu);
        else if (kind == 0x2000u) std::snprintf(buf, sizeof buf, "reset %s\n", (e & 1u) ? "low" : "high");
        else if (kind == 0x3000u) std::snprintf(buf, sizeof buf, "backlight %u\n", e & 0xFFu);
        else std::snprintf(buf, sizeof buf, "delay %u ms\n", e & 0xFFFu);
        out += buf;
        ++i;
    }
    return out;
}

struct recorder {
    std::vector<std::uint16_t> storage;
    q3d::ports::recording_bus bus;
    explicit recorder(std::size_t cap = 1 << 20) : storage(cap), bus(storage.data(), storage.size()) {}
    std::string text() const { return log_text(bus.log(), bus.size()); }
};

} // namespace q3d::test
