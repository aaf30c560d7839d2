@ ports/mcu/src/rp2040_divider.S - the 32-bit division helpers of the ARM EABI on the RP2040's hardware
@ divider, for firmware built without the pico-sdk (whose pico_divider library already does this).
@
@ A Cortex-M0+ has no divide instruction: GCC calls __aeabi_idiv / __aeabi_uidiv (quotient) and
@ __aeabi_idivmod / __aeabi_uidivmod (quotient in r0, remainder in r1), which libgcc implements in
@ 40-70 instructions. Linking this file instead routes every 32-bit division of the program, q3d's
@ per-triangle ones included, to the SIO divider of the calling core (RP2040 datasheet, section SIO:
@ write the dividend and the divisor, the quotient and remainder are valid 8 cycles later). q3d's
@ results do not change: integer division is exact either way.
@
@ Each call executes 15 instructions: two for the zero test, three to mask interrupts and restore the
@ mask, three for the operands and the base, four branches that are the 8-cycle wait (a taken branch
@ costs 2 cycles on the M0+), two result loads and the return. Interrupts are masked around the
@ divider's use, so a handler that divides cannot corrupt an interrupted division: the state of the
@ divider is never shared across an interrupt. Division by zero returns what __aeabi_idiv0 returns
@ for the saturated quotient (as libgcc does; its default returns the value it is given), with the
@ dividend as the remainder. __divsi3 and __udivsi3 are the same entry points, so libgcc's division
@ objects are never linked beside these.
@
@ Not run here (qemu has no RP2040): bench/m0/divider_model.S assembles this file with its own divide
@ macro, of the same instruction count, for qemu's MPS2 board; that is how ./build.sh m0-bench measures
@ this hook (docs/performance.md).
        .syntax unified
        .thumb
#ifndef Q3D_RP2040_DIVIDER_MODEL  // bench/m0/divider_model.S brings its own CPU and divide macro
        .cpu cortex-m0plus
#endif

        .equ SIO_BASE, 0xd0000000
        .equ DIV_UDIVIDEND, 0x060
        .equ DIV_UDIVISOR, 0x064
        .equ DIV_SDIVIDEND, 0x068
        .equ DIV_SDIVISOR, 0x06c
        .equ DIV_QUOTIENT, 0x070
        .equ DIV_REMAINDER, 0x074

#ifndef Q3D_RP2040_DIVIDER_MODEL
@ divide DIVIDEND, DIVISOR (register offsets): r0 / r1 -> r0 quotient, r1 remainder (r2, r3 clobbered).
        .macro divide dividend, divisor
        mrs     r2, primask
        cpsid   i
        ldr     r3, =SIO_BASE
        str     r0, [r3, #\dividend]
        str     r1, [r3, #\divisor]
        b       1f
1:      b       1f
1:      b       1f
1:      b       1f
1:      ldr     r1, [r3, #DIV_REMAINDER]
        ldr     r0, [r3, #DIV_QUOTIENT]
        msr     primask, r2
        bx      lr
        .endm
#endif

        .text
        .align  2
        .global __aeabi_uidiv, __aeabi_uidivmod, __udivsi3
        .type   __aeabi_uidiv, %function
        .type   __aeabi_uidivmod, %function
        .type   __udivsi3, %function
        .thumb_func
__aeabi_uidiv:
        .thumb_func
__aeabi_uidivmod:
        .thumb_func
__udivsi3:
        cmp     r1, #0
        beq     q3d_uidiv_by_zero
        divide  DIV_UDIVIDEND, DIV_UDIVISOR
q3d_uidiv_by_zero:                  @ dividend != 0: UINT32_MAX, else 0
        mov     r1, r0
        cmp     r0, #0
        beq     1f
        movs    r0, #0
        mvns    r0, r0
1:      push    {r1, lr}
        bl      __aeabi_idiv0
        pop     {r1, pc}
        .size   __aeabi_uidiv, . - __aeabi_uidiv
        .ltorg

        .align  2
        .global __aeabi_idiv, __aeabi_idivmod, __divsi3
        .type   __aeabi_idiv, %function
        .type   __aeabi_idivmod, %function
        .type   __divsi3, %function
        .thumb_func
__aeabi_idiv:
        .thumb_func
__aeabi_idivmod:
        .thumb_func
__divsi3:
        cmp     r1, #0
        beq     q3d_idiv_by_zero
        divide  DIV_SDIVIDEND, DIV_SDIVISOR
q3d_idiv_by_zero:                   @ dividend > 0: INT32_MAX, < 0: INT32_MIN, 0: 0
        mov     r1, r0
        cmp     r0, #0
        beq     2f
        movs    r0, #1
        lsls    r0, r0, #31         @ INT32_MIN
        cmp     r1, #0
        blt     2f
        subs    r0, r0, #1          @ INT32_MAX
2:      push    {r1, lr}
        bl      __aeabi_idiv0
        pop     {r1, pc}
        .size   __aeabi_idiv, . - __aeabi_idiv
        .ltorg

        .weak   __aeabi_idiv0
        .type   __aeabi_idiv0, %function
        .thumb_func
__aeabi_idiv0:
        bx      lr
        .size   __aeabi_idiv0, . - __aeabi_idiv0
