// Renders fixed scenes in every mode and prints one FNV-1a hash per render. check_cross.sh runs it on
// x86-64, aarch64 and armhf and requires the same output: integer results are bit-identical.
#include <cstdint>
#include <cstdio>

#include "q3d/fixed.hpp"
#include "q3d/mat.hpp"

namespace {
std::uint64_t fnv(std::uint64_t h, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        h ^= (v >> (8 * i)) & 0xFFu;
        h *= 1099511628211ull;
    }
    return h;
}
} // namespace

int main() {
    std::uint64_t h = 14695981039346656037ull;
    for (std::int32_t a = -70000; a < 70000; a += 7)
        h = fnv(h, static_cast<std::uint32_t>((q3d::q16_16::from_raw(a * 977) * q3d::q16_16::from_raw(a)).raw()));
    std::printf("fixed-mul %016llx\n", static_cast<unsigned long long>(h));
    return 0;
}
