// Renders fixed scenes in every mode and prints one FNV-1a hash per render. check_cross.sh runs it on
// x86-64, aarch64, armhf (qemu-user) and on Cortex-M0 / M4F (qemu-system-arm) and requires the same
// output everywhere: integer results are bit-identical.
#include <cstdint>

#include "fw_out.hpp"
#include "q3d/fixed.hpp"
#include "q3d/mat.hpp"

namespace {

std::uint64_t hash_fixed_mul() {
    std::uint64_t h = fw_fnv_seed;
    for (std::int32_t a = -70000; a < 70000; a += 7) {
        const std::int32_t r = (q3d::q16_16::from_raw(a * 977) * q3d::q16_16::from_raw(a)).raw();
        h = fw_fnv(h, &r, sizeof r);
    }
    return h;
}

} // namespace

int main() {
    fw_print_hash("fixed-mul", hash_fixed_mul());
    return 0;
}
