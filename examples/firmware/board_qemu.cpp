// examples/firmware/board_qemu.cpp - the micro:bit and MPS2-AN386 models of qemu-system-arm: nothing
// to set up, the console over ARM semihosting (ports/mcu/baremetal: the start-up, the linker scripts
// and the semihosting calls, shared with tests/firmware and bench/m0). The SPI side is spi_model.cpp.
#include "baremetal.hpp"
#include "board.hpp"

namespace board {

void init() {}

void console(const char* text) { q3d_fw_write(text); }

} // namespace board
