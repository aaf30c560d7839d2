// ports/mcu/baremetal/startup.cpp - what runs before main() on a Cortex-M, in C++ (no assembly file),
// for the bare-metal programs under qemu-system-arm (examples/firmware, tests/firmware, bench/m0; the
// linker scripts microbit.ld and mps2-an386.ld beside this file; cmake/Q3dBaremetal.cmake links them):
// the vector table the core reads at reset, then the reset handler that makes C++ work:
//   1. (Cortex-M4F) the FPU on: hard-float code may move integers through FPU registers;
//   2. .data copied from its load address in flash to RAM (initialised globals);
//   3. .bss zeroed (globals without an initialiser);
//   4. the free RAM from the end of .bss to the stack pointer painted with a known word, so that
//      q3d_fw_stack_used() (baremetal.hpp) finds the deepest word the stack has written;
//   5. main(), then the end of the program with its result (q3d_fw_exit).
// Text out and the exit go over ARM semihosting (baremetal.hpp). No libc start-up, no heap, no static
// constructors (a firmware that has them calls __libc_init_array() between steps 3 and 4). On a
// vendor SDK, use the SDK's start-up instead.
#include <cstdint>

#include "baremetal.hpp"

extern "C" {
extern std::uint32_t __stack_top, __stack_limit, __data_load, __data_start, __data_end, __bss_start, __bss_end;
int main();
[[noreturn]] void q3d_reset_handler();
[[noreturn]] void q3d_fault_handler();
}

namespace {
// A semihosting call: operation in r0, argument block pointer in r1, BKPT 0xAB (Thumb); the debugger
// (qemu) serves it.
std::uint32_t semihost(std::uint32_t op, const void* arg) {
    register std::uint32_t r0 __asm__("r0") = op;
    register const void* r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

constexpr std::uint32_t stack_paint = 0x5AC3E11Du;  // a word no pointer or small integer looks like

std::uint32_t* stack_pointer() {
    std::uint32_t* sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    return sp;
}

// Paints [from, the caller's stack pointer): below the stack pointer nothing is live (no interrupt
// handlers run here), so the painter may write right up to it.
__attribute__((noinline)) void paint_below_sp(std::uint32_t* from) {
    std::uint32_t* const sp = stack_pointer();
    for (volatile std::uint32_t* p = from; p < sp; ++p) *p = stack_paint;
}

std::uint32_t bytes_between(const std::uint32_t* low, const std::uint32_t* high) {
    return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(high) - reinterpret_cast<std::uintptr_t>(low));
}
} // namespace

extern "C" void q3d_fw_stack_paint() { paint_below_sp(&__stack_limit); }

extern "C" std::uint32_t q3d_fw_stack_used() {
    // The reserve's lowest word still painted: the deepest use is inside the reserve, scan it alone
    // (the MPS2's 4 MiB of free RAM would take a million loads). Else scan all the free RAM.
    const volatile std::uint32_t* p = *static_cast<volatile std::uint32_t*>(&__stack_limit) == stack_paint
                                          ? &__stack_limit : &__bss_end;
    while (p < &__stack_top && *p == stack_paint) ++p;
    return bytes_between(const_cast<const std::uint32_t*>(p), &__stack_top);
}

extern "C" std::uint32_t q3d_fw_stack_reserved() { return bytes_between(&__stack_limit, &__stack_top); }

extern "C" void q3d_fw_write(const char* text) { semihost(0x04, text); }

extern "C" void q3d_fw_write_number(const char* label, std::uint32_t value) {
    char text[11];
    int n = 10;
    text[n] = 0;
    do {
        text[--n] = static_cast<char>('0' + value % 10);
        value /= 10;
    } while (value != 0);
    q3d_fw_write(label);
    q3d_fw_write(text + n);
    q3d_fw_write("\n");
}

extern "C" void q3d_fw_exit(int code) {
    // SYS_EXIT with ADP_Stopped_ApplicationExit (0x20026) for success, RunTimeErrorUnknown (0x20023)
    // else: ARMv6-M has no 64-bit form that would carry the code itself.
    semihost(0x18, reinterpret_cast<const void*>(code == 0 ? 0x20026u : 0x20023u));
    for (;;) {
    }
}

extern "C" void q3d_reset_handler() {
#if defined(__ARM_FP)
    volatile std::uint32_t* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
    *cpacr = *cpacr | (0xFu << 20);  // CP10 and CP11: full access
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    const std::uint32_t* from = &__data_load;
    for (std::uint32_t* to = &__data_start; to < &__data_end;) *to++ = *from++;
    for (std::uint32_t* to = &__bss_start; to < &__bss_end;) *to++ = 0;
    paint_below_sp(&__bss_end);
    q3d_fw_exit(main());
}

// Every fault lands here: say so and stop (a real firmware might log the stacked PC first).
extern "C" void q3d_fault_handler() {
    q3d_fw_write("firmware: hard fault\n");
    q3d_fw_exit(1);
}

// The first 16 entries: initial stack pointer, reset, NMI, HardFault, then the M3+ faults (unused on
// the M0), reserved words, SVCall, PendSV, SysTick. Device interrupts would follow.
__attribute__((section(".isr_vector"), used)) const void* const q3d_vectors[16] = {
    &__stack_top,
    reinterpret_cast<const void*>(&q3d_reset_handler),
    reinterpret_cast<const void*>(&q3d_fault_handler),  // NMI
    reinterpret_cast<const void*>(&q3d_fault_handler),  // HardFault
    reinterpret_cast<const void*>(&q3d_fault_handler),  // MemManage
    reinterpret_cast<const void*>(&q3d_fault_handler),  // BusFault
    reinterpret_cast<const void*>(&q3d_fault_handler),  // UsageFault
};
