// tests/firmware/stack_reserve.cpp - the program check_stack_reserve.sh links against
// ports/mcu/baremetal/microbit.ld: STATIC_BYTES of .bss (-DSTATIC_BYTES) and a call chain that uses
// about 1 KiB of stack; it prints the stack high-water mark and the reserve, and fails if the mark is
// not within (1 KiB, the reserve].
#include <cstdint>

#include "baremetal.hpp"

namespace {
volatile std::uint8_t statics[STATIC_BYTES];

// About 1 KiB of stack that the compiler cannot fold away.
__attribute__((noinline)) std::uint32_t deep(volatile std::uint8_t* out) {
    volatile std::uint8_t frame[1024];
    for (int i = 0; i < 1024; ++i) frame[i] = static_cast<std::uint8_t>(i);
    *out = frame[1023];
    return frame[17];
}
} // namespace

int main() {
    deep(&statics[0]);
    const std::uint32_t used = q3d_fw_stack_used(), reserved = q3d_fw_stack_reserved();
    q3d_fw_write_number("stack used ", used);
    q3d_fw_write_number("stack reserved ", reserved);
    return used > 1024 && used <= reserved ? 0 : 1;
}
