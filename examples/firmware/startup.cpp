// examples/firmware/startup.cpp - what runs before main() on a Cortex-M, in C++ (no assembly file):
// the vector table the core reads at reset, then the reset handler that makes C++ work:
//   1. (Cortex-M4F) the FPU on: hard-float code may move integers through FPU registers;
//   2. .data copied from its load address in flash to RAM (initialised globals);
//   3. .bss zeroed (globals without an initialiser);
//   4. main(), then board::finish() with its result.
// Symbols come from the linker script (microbit.ld, mps2_an386.ld). No libc start-up, no heap, no
// static constructors with side effects in this example (a firmware that has them calls
// __libc_init_array() between steps 3 and 4). On a vendor SDK, use the SDK's start-up instead.
#include <cstdint>

#include "board.hpp"

extern "C" {
extern std::uint32_t __stack_top, __data_load, __data_start, __data_end, __bss_start, __bss_end;
int main();
[[noreturn]] void example_reset();
[[noreturn]] void example_fault();
}

extern "C" void example_reset() {
#if defined(__ARM_FP)
    volatile std::uint32_t* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
    *cpacr = *cpacr | (0xFu << 20);  // CP10 and CP11: full access
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    const std::uint32_t* from = &__data_load;
    for (std::uint32_t* to = &__data_start; to < &__data_end;) *to++ = *from++;
    for (std::uint32_t* to = &__bss_start; to < &__bss_end;) *to++ = 0;
    board::finish(main());
}

// Every fault lands here: say so and stop (a real firmware might log the stacked PC first).
extern "C" void example_fault() {
    board::console("firmware: fault\n");
    board::finish(3);
}

// The first 16 entries: initial stack pointer, reset, NMI, HardFault, then the M3+ faults (unused on
// the M0), reserved words, SVCall, PendSV, SysTick. Device interrupts would follow.
__attribute__((section(".vectors"), used)) const void* const example_vectors[16] = {
    &__stack_top,
    reinterpret_cast<const void*>(&example_reset),
    reinterpret_cast<const void*>(&example_fault),  // NMI
    reinterpret_cast<const void*>(&example_fault),  // HardFault
    reinterpret_cast<const void*>(&example_fault),  // MemManage
    reinterpret_cast<const void*>(&example_fault),  // BusFault
    reinterpret_cast<const void*>(&example_fault),  // UsageFault
};
