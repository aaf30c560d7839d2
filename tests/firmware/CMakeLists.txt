# Firmware-style programs, built by the cross presets (cortex-m0, cortex-m4f, aarch64, armhf) and by a
# native configure for comparison:
#   q3d_firmware_api      a static library whose one translation unit instantiates the public API's
#                         templates (otherwise header-only code would escape the symbol check)
#   q3d_firmware_gouraud  a linked program that uses only Gouraud shading (the Phong code must not be
#                         linked; check_objects.sh looks at its symbols)
#   q3d_firmware_scene    renders fixed scenes in every mode and prints their hashes; check_cross.sh
#                         compares x86-64, aarch64, armhf (qemu-user), Cortex-M0 and M4F (qemu-system-arm)
# The panel drivers are header-only; firmware includes them straight from ports/.
set(q3d_fw_ports_include ${PROJECT_SOURCE_DIR}/ports/include ${PROJECT_SOURCE_DIR}/ports/mcu/include)
add_library(q3d_firmware_api STATIC firmware_api.cpp)
target_link_libraries(q3d_firmware_api PRIVATE q3d::q3d)
target_include_directories(q3d_firmware_api PRIVATE ${q3d_fw_ports_include})
q3d_warnings(q3d_firmware_api)

set(q3d_fw_link "")
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(q3d_fw_link --specs=nosys.specs)
endif()

add_executable(q3d_firmware_gouraud firmware_gouraud.cpp)
target_link_libraries(q3d_firmware_gouraud PRIVATE q3d::q3d)
target_link_options(q3d_firmware_gouraud PRIVATE ${q3d_fw_link})
q3d_warnings(q3d_firmware_gouraud)

add_executable(q3d_firmware_scene firmware_scene.cpp)
target_link_libraries(q3d_firmware_scene PRIVATE q3d::q3d)
q3d_warnings(q3d_firmware_scene)
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  # Bare metal under qemu-system-arm: micro:bit (Cortex-M0) or MPS2-AN386 (Cortex-M4F).
  if(CMAKE_SYSTEM_PROCESSOR STREQUAL "cortex-m0")
    set(q3d_fw_board microbit)
  else()
    set(q3d_fw_board mps2-an386)
  endif()
  # Its stack: every mode without vertex memory (draw_indexed's per-corner path), 4,820 bytes at the
  # deepest on the micro:bit (q3d_fw_stack_used() at the end of main), reserved with a margin.
  q3d_baremetal(q3d_firmware_scene ${q3d_fw_board} STACK_BYTES 5120)
elseif(CMAKE_CROSSCOMPILING)
  target_link_options(q3d_firmware_scene PRIVATE -static)
endif()
