/* ports/mcu/baremetal/microbit.ld - micro:bit (nRF51822, Cortex-M0): 256 KiB flash at 0, 16 KiB of RAM
 * at 0x20000000.
 * Flash holds the vectors, code, constants (the mesh) and the initial values of .data; RAM holds
 * .data, .bss (buffers, the scene) and the stack, which grows down from the top of RAM.
 * Check what is left for the stack: arm-none-eabi-size the .elf, RAM minus .data minus .bss. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 16K
}
ENTRY(q3d_reset_handler)
SECTIONS
{
  .text : {
    KEEP(*(.isr_vector))       /* the core reads the vector table at address 0 */
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH
  __data_load = LOADADDR(.data);
  .data : { __data_start = .; *(.data*) . = ALIGN(4); __data_end = .; } > RAM AT > FLASH
  .bss (NOLOAD) : { __bss_start = .; *(.bss*) *(COMMON) . = ALIGN(4); __bss_end = .; } > RAM
  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
}
