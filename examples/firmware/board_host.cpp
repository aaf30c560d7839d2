// examples/firmware/board_host.cpp - the example on the PC: the console is stdout. The SPI side is
// spi_model.cpp, as on the qemu boards, so the host prints the CRC the boards must print.
#include <cstdio>

#include "board.hpp"

namespace board {

void init() {}
void console(const char* text) { std::fputs(text, stdout); }

} // namespace board
