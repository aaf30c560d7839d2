# q3d_baremetal(TARGET BOARD): link TARGET as a bare-metal program for qemu-system-arm's BOARD
# (microbit: nRF51 Cortex-M0, 16 KiB RAM; mps2-an386: 4 MiB RAM): the one start-up and the board's
# linker script from ports/mcu/baremetal/, no libc start-up files, a link map beside the image.
# Used by examples/firmware, tests/firmware and bench/m0 on the Cortex-M presets.
function(q3d_baremetal target board)
  set(dir ${PROJECT_SOURCE_DIR}/ports/mcu/baremetal)
  target_sources(${target} PRIVATE ${dir}/startup.cpp)
  target_include_directories(${target} PRIVATE ${dir})
  target_compile_definitions(${target} PRIVATE Q3D_FW_BAREMETAL)
  target_link_options(${target} PRIVATE -nostartfiles --specs=nano.specs -T${dir}/${board}.ld
    -Wl,-Map=$<TARGET_FILE:${target}>.map)
  set_target_properties(${target} PROPERTIES LINK_DEPENDS ${dir}/${board}.ld)
endfunction()
