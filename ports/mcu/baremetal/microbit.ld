/* ports/mcu/baremetal/microbit.ld - micro:bit (nRF51822, Cortex-M0): 256 KiB flash at 0, 16 KiB of RAM
 * at 0x20000000.
 * Flash holds the vectors, code, constants (the mesh) and the initial values of .data; RAM holds
 * .data, .bss (buffers, the scene) and the stack, which grows down from the top of RAM.
 * The stack reserve: __q3d_stack_bytes (q3d_baremetal's STACK_BYTES, -Wl,--defsym; 4K if not given)
 * below the top of RAM, from __stack_limit to __stack_top. The link fails when .data + .bss + that
 * reserve exceed the RAM; size it from the program's measured high-water mark (docs/porting.md). */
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
  PROVIDE(__q3d_stack_bytes = 4K);
  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  __stack_limit = __stack_top - __q3d_stack_bytes;
  ASSERT(__q3d_stack_bytes % 8 == 0, "q3d: the stack reserve (Q3D_STACK_BYTES) must be a multiple of 8")
  ASSERT(__stack_limit >= __bss_end, "q3d: .data + .bss + the stack reserve (Q3D_STACK_BYTES) exceed the RAM")
}
