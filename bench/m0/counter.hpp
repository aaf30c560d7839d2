// bench/m0/counter.hpp - the instruction counter, its calibration and the stack high-water mark.
//
// Counting: qemu-system-arm runs with -icount shift=0, so its virtual clock advances exactly 1 ns per
// executed instruction. The MPS2 boards' CMSDK APB timer 0 (0x40000000, a 32-bit down-counter) is clocked
// from the 25 MHz system clock of that virtual time: one tick every 40 instructions. Its 32 bits wrap
// after 171e9 instructions, so no interrupt is needed. (qemu 7.2's semihosting SYS_ELAPSED returns host
// nanoseconds, not virtual ones: it changes from run to run, so it is not used.) calibrate() checks the
// factor on a loop of a known instruction count; the counter resolves 40 instructions per reading.
//
// Stack: fill_stack() paints the stack reserve below the caller's frame (ports/mcu/baremetal's
// q3d_fw_stack_paint; the start-up painted all the free RAM before main); stack_high_water() returns
// the bytes from the top of RAM (the initial stack pointer) down to the deepest word changed
// (q3d_fw_stack_used).
//
// On the host (the native build that checks the CRCs) every count is 0.
#pragma once
#include <cstdint>

#if defined(Q3D_FW_BAREMETAL)
#include "baremetal.hpp"
#endif

namespace m0bench {

inline constexpr std::uint32_t instructions_per_tick = 40;  // 1 GHz of virtual time / 25 MHz

#if defined(Q3D_FW_BAREMETAL)
inline volatile std::uint32_t* timer0() { return reinterpret_cast<volatile std::uint32_t*>(0x40000000u); }

inline void start_counter() {
    timer0()[0] = 0;            // CTRL: stop
    timer0()[2] = 0xFFFFFFFFu;  // RELOAD
    timer0()[1] = 0xFFFFFFFFu;  // VALUE
    timer0()[0] = 1;            // CTRL: enable
}

// Instructions since start_counter(), to 40 instructions.
inline std::uint64_t instructions_now() {
    return std::uint64_t(0xFFFFFFFFu - timer0()[1]) * instructions_per_tick;
}

// A loop of exactly 2 instructions per turn (subs, bne).
__attribute__((noinline)) inline void known_loop(std::uint32_t turns) {
    __asm__ volatile(".syntax unified\n1: subs %0, %0, #1\n\tbne 1b" : "+l"(turns) : : "cc");
}

// The stack reserve painted again below the caller's frame (baremetal.hpp); the pointer is unused
// (kept for the callers' form).
inline std::uint32_t* fill_stack() {
    q3d_fw_stack_paint();
    return nullptr;
}

// Bytes of stack used since the last fill_stack(), from the top of RAM down to the deepest changed word.
inline std::uint32_t stack_high_water(const std::uint32_t*) { return q3d_fw_stack_used(); }
#else
inline std::uint32_t* fill_stack() { return nullptr; }
inline std::uint32_t stack_high_water(const std::uint32_t*) { return 0; }
inline void start_counter() {}
inline std::uint64_t instructions_now() { return 0; }
#endif

struct calibration {
    std::uint64_t expected = 0, measured = 0;
};

inline calibration calibrate() {
    calibration c;
#if defined(Q3D_FW_BAREMETAL)
    constexpr std::uint32_t turns = 5000000;
    const std::uint64_t t0 = instructions_now();
    known_loop(turns);
    c.measured = instructions_now() - t0;
    c.expected = 2ull * turns;
#endif
    return c;
}

} // namespace m0bench
