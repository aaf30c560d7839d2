// ports/mcu/baremetal/baremetal.hpp - what startup.cpp gives a bare-metal program under qemu-system-arm:
// text out and the end of the program, both over ARM semihosting (qemu -semihosting-config enable=on),
// and the stack's high-water mark.
//
// Stack: the linker script reserves Q3D_STACK_BYTES (q3d_baremetal's STACK_BYTES) below the top of
// RAM, from __stack_limit up to __stack_top, and fails the link when .data + .bss + that reserve
// exceed the RAM. The start-up paints all the free RAM between the end of .bss and the stack pointer
// with a known word before main(); q3d_fw_stack_used() scans up for the first word no longer painted.
// The figure is a lower bound of the need in principle (a frame that skips words it reserved is not
// seen below its lowest written word), exact in practice: every call pushes its return address.
#pragma once
#include <cstdint>

extern "C" {
void q3d_fw_write(const char* text);     // SYS_WRITE0: a NUL-terminated string to the host
void q3d_fw_write_number(const char* label, std::uint32_t value);  // "label" "value in decimal" "\n"
[[noreturn]] void q3d_fw_exit(int code);  // SYS_EXIT: 0 success, anything else failure
// Bytes from the top of RAM down to the deepest word the stack has written since the last paint
// (reset, or q3d_fw_stack_paint). Beyond the reserve it still measures, through all the free RAM;
// past that the stack has overwritten .bss and the figure is the whole free RAM.
std::uint32_t q3d_fw_stack_used();
// Paints the reserve again, from __stack_limit to the caller's stack pointer, to measure one part of a
// program (m0-bench: each row). Below __stack_limit the paint of the reset stays: once the reserve
// has been exceeded, q3d_fw_stack_used() reports the deepest use since reset.
void q3d_fw_stack_paint();
std::uint32_t q3d_fw_stack_reserved();  // the linker script's reserve, bytes (Q3D_STACK_BYTES)
}
