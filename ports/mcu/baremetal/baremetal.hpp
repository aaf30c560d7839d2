// ports/mcu/baremetal/baremetal.hpp - what startup.cpp gives a bare-metal program under qemu-system-arm:
// text out and the end of the program, both over ARM semihosting (qemu -semihosting-config enable=on).
#pragma once

extern "C" {
void q3d_fw_write(const char* text);     // SYS_WRITE0: a NUL-terminated string to the host
[[noreturn]] void q3d_fw_exit(int code);  // SYS_EXIT: 0 success, anything else failure
}
