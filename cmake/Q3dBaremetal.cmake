# q3d_baremetal(TARGET BOARD [STACK_BYTES N]): link TARGET as a bare-metal program for qemu-system-arm's
# BOARD (microbit: nRF51 Cortex-M0, 16 KiB RAM; mps2-an386: 4 MiB RAM): the one start-up and the board's
# linker script from ports/mcu/baremetal/, no libc start-up files, a link map beside the image.
# STACK_BYTES: the stack the linker script reserves below the top of RAM (-Wl,--defsym
# __q3d_stack_bytes=N; a multiple of 8; the script's default if not given: 4 KiB on the micro:bit,
# 64 KiB on the MPS2). The link fails when .data + .bss + N exceed the board's RAM. Size N from the
# measured high-water mark of the program's mode (Q3D_STACK_BYTES_<MODE> below; docs/porting.md).
# Used by examples/firmware, tests/firmware and bench/m0 on the Cortex-M presets.
#
# Q3D_STACK_BYTES_<MODE>: a stack reserve per shading mode for a firmware like examples/firmware (one
# mode, the scene drawn in bands): m0-bench's largest stack high-water mark of the mode on cortex-m0
# (the stack_bytes column of build/m0-bench/m0-bench.csv, ./build.sh m0-bench: flat 1,956, gouraud
# 1,692, phong 1,828, combined 2,096, adaptive 3,524 bytes) plus 512 bytes for the firmware's own
# frames (the panel driver and the double-buffered band loop: examples/firmware measures 2,268 bytes
# in phong), rounded up to 256 bytes.
set(Q3D_STACK_BYTES_FLAT 2560)
set(Q3D_STACK_BYTES_GOURAUD 2304)
set(Q3D_STACK_BYTES_PHONG 2560)
set(Q3D_STACK_BYTES_COMBINED 2816)
set(Q3D_STACK_BYTES_ADAPTIVE 4096)

function(q3d_baremetal target board)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "STACK_BYTES" "")
  set(dir ${PROJECT_SOURCE_DIR}/ports/mcu/baremetal)
  target_sources(${target} PRIVATE ${dir}/startup.cpp)
  target_include_directories(${target} PRIVATE ${dir})
  target_compile_definitions(${target} PRIVATE Q3D_FW_BAREMETAL)
  target_link_options(${target} PRIVATE -nostartfiles --specs=nano.specs -T${dir}/${board}.ld
    -Wl,-Map=$<TARGET_FILE:${target}>.map)
  if(arg_STACK_BYTES)
    target_link_options(${target} PRIVATE -Wl,--defsym,__q3d_stack_bytes=${arg_STACK_BYTES})
  endif()
  set_target_properties(${target} PROPERTIES LINK_DEPENDS ${dir}/${board}.ld)
endfunction()
