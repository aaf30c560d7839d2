// examples/firmware/board_qemu.cpp - the micro:bit and MPS2-AN386 models of qemu-system-arm: nothing
// to set up, the console over ARM semihosting (qemu -semihosting-config enable=on), the end of the
// program as a semihosting exit. The SPI side is spi_model.cpp.
#include <cstdint>

#include "board.hpp"

namespace {
// A semihosting call: operation in r0, argument in r1, then BKPT 0xAB; the debugger (qemu) serves it.
std::uint32_t semihost(std::uint32_t op, const void* arg) {
    register std::uint32_t r0 __asm__("r0") = op;
    register const void* r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}
} // namespace

namespace board {

void init() {}

void console(const char* text) { semihost(0x04, text); }  // SYS_WRITE0: a NUL-terminated string

void finish(int code) {
    // SYS_EXIT: ADP_Stopped_ApplicationExit (0x20026) for success, RunTimeErrorUnknown (0x20023) else
    // (ARMv6-M has no 64-bit form that would carry the code itself).
    semihost(0x18, reinterpret_cast<const void*>(code == 0 ? 0x20026u : 0x20023u));
    for (;;) {
    }
}

} // namespace board
