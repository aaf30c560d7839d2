// examples/firmware/board.hpp - what the example needs from a board, as plain functions.
//
// Porting the example to a real board means writing these (a board_<name>.cpp), nothing else:
// docs/porting.md shows them for RP2040 (pico-sdk), STM32 (HAL) and ESP32 (esp-idf). The two boards
// here are qemu-system-arm models and the host:
//   board_qemu.cpp  micro:bit (nRF51, Cortex-M0) and MPS2-AN386 (Cortex-M4F) under qemu: the console is
//                   ARM semihosting; start-up and linker scripts in ports/mcu/baremetal/
//   board_host.cpp  the same program on the PC (stdout), which prints the CRC the boards must print
// Neither qemu model has an SPI panel, so both share spi_model.cpp: SPI into a model of the glass
// (the CRC of the pixel bytes), the DMA modelled as reading the bytes only when the transfer
// completes, so a band buffer overwritten while "on the wire" changes the CRC.
#pragma once
#include <cstddef>
#include <cstdint>

namespace board {

void init();                        // clocks, pins, the SPI peripheral and its DMA channel
void console(const char* text);     // text to the developer (UART, RTT, semihosting, stdout)

// SPI to the panel, mode 0, MSB first. spi_write blocks until the last bit is out; spi_start arms
// the DMA and returns at once (the bytes must stay untouched until spi_wait returns); spi_wait blocks
// until the transfer in flight (if any) is complete and returns false if it failed.
void spi_write(const std::uint8_t* bytes, std::size_t n);
void spi_start(const std::uint8_t* bytes, std::size_t n);
bool spi_wait();
inline constexpr std::size_t spi_dma_max = 65535;  // the longest transfer one DMA descriptor takes

void set_dc(bool data);           // the panel's D/C line: false = command, true = data
void set_cs(bool selected);       // chip select (active low on the wire)
void set_reset(bool asserted);    // the panel's RESET line (active low on the wire)
void delay_ms(std::uint32_t ms);

// Only on the two model boards (spi_model.cpp): the CRC-32 of every byte written after a RAMWR
// command, i.e. of the frame as the glass received it.
std::uint32_t glass_crc();
void glass_crc_reset();  // forget what init sent (its clear of the glass): the next frame alone

} // namespace board
