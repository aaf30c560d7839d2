// bench/m0/text_out.hpp - one output line built in a buffer, then written with tests/firmware's
// q3d_fw_write (fw_out.hpp: ARM semihosting on bare metal, stdout on the host). No printf.
#pragma once
#include <cstdint>

#include "fw_out.hpp"

namespace m0bench {

class line {
public:
    line& text(const char* s) {
        while (*s != 0 && n_ < sizeof buf_ - 2) buf_[n_++] = *s++;
        return *this;
    }
    line& num(std::uint64_t v) {
        char d[21];
        int i = 0;
        do {
            d[i++] = static_cast<char>('0' + v % 10);
            v /= 10;
        } while (v != 0);
        while (i > 0 && n_ < sizeof buf_ - 2) buf_[n_++] = d[--i];
        return *this;
    }
    line& hex32(std::uint32_t v) {
        for (int i = 7; i >= 0 && n_ < sizeof buf_ - 2; --i) buf_[n_++] = "0123456789abcdef"[(v >> (4 * i)) & 0xFu];
        return *this;
    }
    // An LSB budget from LSB << 8: "0.5", "1", "2.25" (up to two decimals, trailing zeros dropped).
    line& budget(std::uint32_t q8) {
        num(q8 >> 8);
        const std::uint32_t hundredths = ((q8 & 0xFFu) * 100u + 128u) >> 8;
        if (hundredths == 0) return *this;
        text(".");
        buf_[n_++] = static_cast<char>('0' + hundredths / 10);
        if (hundredths % 10 != 0) buf_[n_++] = static_cast<char>('0' + hundredths % 10);
        return *this;
    }
    line& sep() { return text(","); }
    void end() {
        buf_[n_++] = '\n';
        buf_[n_] = 0;
        q3d_fw_write(buf_);
        n_ = 0;
    }

private:
    char buf_[160];
    unsigned n_ = 0;
};

} // namespace m0bench
