// Minimal bare-metal start-up for running firmware_scene under qemu-system-arm (micro:bit for the
// Cortex-M0, MPS2-AN386 for the Cortex-M4F): a vector table, .data/.bss set-up, main(), and output and
// exit through ARM semihosting (qemu -semihosting). No libc start-up, no heap.
#include <cstdint>

extern "C" {
extern std::uint32_t __stack_top, __data_load, __data_start, __data_end, __bss_start, __bss_end;
int main();
void q3d_reset_handler();
void q3d_fault_handler();
}

namespace {
// Semihosting call: operation in r0, argument block pointer in r1, BKPT 0xAB (Thumb).
std::uint32_t semihost(std::uint32_t op, const void* arg) {
    register std::uint32_t r0 __asm__("r0") = op;
    register const void* r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

[[noreturn]] void semihost_exit(int code) {
    // SYS_EXIT with ADP_Stopped_ApplicationExit (0x20026); qemu takes the reason, and the code in the
    // 64-bit form is not available on ARMv6-M, so failures use a distinct reason (RunTimeErrorUnknown).
    semihost(0x18, reinterpret_cast<const void*>(code == 0 ? 0x20026u : 0x20023u));
    for (;;) {
    }
}
} // namespace

extern "C" void q3d_fw_write(const char* s) { semihost(0x04, s); }  // SYS_WRITE0

extern "C" void q3d_reset_handler() {
#if defined(__ARM_FP)
    // Hard-float ABI builds may keep integers in FPU registers (GCC spills and moves through them), so
    // the FPU must be on before any C++ runs: full access for CP10 and CP11 in CPACR.
    volatile std::uint32_t* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
    *cpacr = *cpacr | (0xFu << 20);
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    const std::uint32_t* src = &__data_load;
    for (std::uint32_t* d = &__data_start; d < &__data_end;) *d++ = *src++;
    for (std::uint32_t* d = &__bss_start; d < &__bss_end;) *d++ = 0;
    semihost_exit(main());
}

extern "C" void q3d_fault_handler() {
    q3d_fw_write("firmware: hard fault\n");
    semihost_exit(1);
}

__attribute__((section(".isr_vector"), used)) const void* const q3d_vectors[16] = {
    &__stack_top, reinterpret_cast<const void*>(&q3d_reset_handler),
    reinterpret_cast<const void*>(&q3d_fault_handler), reinterpret_cast<const void*>(&q3d_fault_handler),
    reinterpret_cast<const void*>(&q3d_fault_handler), reinterpret_cast<const void*>(&q3d_fault_handler),
    reinterpret_cast<const void*>(&q3d_fault_handler)};
