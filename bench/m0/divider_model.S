@ bench/m0/divider_model.S - ports/mcu/src/rp2040_divider.S as m0-bench runs it, on qemu's MPS2-AN385
@ board (a Cortex-M3 core, which runs the ARMv6-M programs unchanged) where no SIO divider exists.
@ The port's file is assembled as it is, entry points and zero paths included; only its divide macro
@ is replaced, instruction for instruction: the two SIO register stores become stores to a scratch
@ pair in RAM, and the four wait branches and two result loads become the M3's divide, a
@ multiply-subtract for the remainder, a move and three branches. So a program linked with this
@ file executes, per division, the instructions it executes on an RP2040 with the port's file (run.sh
@ checks the two path lengths; instructions, not cycles: the hardware's 8 cycles are the four
@ branches there). Results are exact either way: the frame CRCs must not change.
#define Q3D_RP2040_DIVIDER_MODEL
        .syntax unified
        .cpu cortex-m3
        .thumb

        .macro divide dividend, divisor
        mrs     r2, primask
        cpsid   i
        ldr     r3, =q3d_divider_scratch
        str     r0, [r3, #0]
        str     r1, [r3, #4]
        .if \dividend == DIV_UDIVIDEND
        udiv    ip, r0, r1
        .else
        sdiv    ip, r0, r1
        .endif
        mls     r1, ip, r1, r0
        mov     r0, ip
        b       1f
1:      b       1f
1:      b       1f
1:      msr     primask, r2
        bx      lr
        .endm

#include "../../ports/mcu/src/rp2040_divider.S"

        .bss
        .align  2
q3d_divider_scratch:
        .space  8
