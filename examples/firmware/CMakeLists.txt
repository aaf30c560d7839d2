# examples/firmware: the example firmware (see main.cpp). On the Cortex-M presets it is a bare-metal
# image for qemu-system-arm's micro:bit (cortex-m0, 6-line bands in 16 KiB of RAM) or MPS2-AN386
# (cortex-m4f, 16-line bands), with the stack reserve of its mode (phong: Q3D_STACK_BYTES_PHONG,
# cmake/Q3dBaremetal.cmake; the link fails if the bands, the scene and that stack exceed the RAM).
# The micro:bit draws without the fast path's memory, whose per-corner vertex loop goes deeper: its
# stack high-water mark is 3,180 bytes (the program prints it), so it reserves 3,840 (the mark plus
# 512, rounded up to 256), and 8-line bands (11,520 bytes) no longer leave room for it. On the host,
# q3d_example_firmware_host runs the same code and checks
# the glass CRC against a whole-frame render (CTest q3d_example_firmware_host). run_qemu.sh runs the
# boards and compares their CRC with the host's (./build.sh examples, CI).
set(example_fw_common main.cpp spi_model.cpp)
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  if(CMAKE_SYSTEM_PROCESSOR STREQUAL "cortex-m0")
    set(example_board microbit)
    set(example_lines 6)
    set(example_stack 3840)
  else()
    set(example_board mps2-an386)
    set(example_lines 16)
    set(example_stack ${Q3D_STACK_BYTES_PHONG})
  endif()
  add_executable(q3d_example_firmware ${example_fw_common} board_qemu.cpp)
  # The fast path's memory (main.cpp) where the RAM holds it: not in the micro:bit's 16 KiB.
  if(example_board STREQUAL "microbit")
    set(example_fast_path 0)
  else()
    set(example_fast_path 1)
  endif()
  target_compile_definitions(q3d_example_firmware PRIVATE EXAMPLE_BAND_LINES=${example_lines}
    EXAMPLE_FAST_PATH=${example_fast_path})
  # ports/mcu/baremetal: start-up, linker script, the stack reserve of the example's mode (phong)
  q3d_baremetal(q3d_example_firmware ${example_board} STACK_BYTES ${example_stack})
else()
  add_executable(q3d_example_firmware ${example_fw_common} board_host.cpp host_reference.cpp)
  target_compile_definitions(q3d_example_firmware PRIVATE EXAMPLE_HOST)
  if(Q3D_BUILD_TESTS)
    add_test(NAME q3d_example_firmware_host COMMAND q3d_example_firmware)
    set_tests_properties(q3d_example_firmware_host PROPERTIES PASS_REGULAR_EXPRESSION "frame crc32 [0-9a-f]+")
  endif()
endif()
target_link_libraries(q3d_example_firmware PRIVATE q3d::q3d)
target_include_directories(q3d_example_firmware PRIVATE ${PROJECT_SOURCE_DIR}/ports/include)
q3d_warnings(q3d_example_firmware)
