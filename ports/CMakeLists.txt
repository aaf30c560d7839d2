# ports/: panel drivers over the bus contract (header-only, lib/'s rules: no heap, no float, no exceptions)
# and the transports. q3d_ports is what firmware links; the Linux transport q3d_port_linux (spidev +
# libgpiod) is in linux/, configured only when the target system is Linux. Nothing here uses host_sim/:
# the programs over both (q3d-pi) are in apps/.
add_library(q3d_ports INTERFACE)
add_library(q3d::ports ALIAS q3d_ports)
target_include_directories(q3d_ports INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/mcu/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/mock/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(q3d_ports INTERFACE q3d::q3d)
target_compile_features(q3d_ports INTERFACE cxx_std_17)
set_target_properties(q3d_ports PROPERTIES EXPORT_NAME ports)
if(Q3D_INSTALL)
  foreach(dir include mcu/include mock/include)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/ DESTINATION include)
  endforeach()
  install(TARGETS q3d_ports EXPORT q3dTargets)
  # The RP2040 division hook is a source file the firmware adds to its own build (docs/porting.md).
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/mcu/src/rp2040_divider.S DESTINATION share/q3d/ports/mcu)
endif()

# q3d::ports is always there (the README's firmware snippet links it); the Linux transport only with
# Q3D_BUILD_PORTS (on for the top-level project). MCU builds (CMAKE_SYSTEM_NAME Generic) get the
# drivers alone and hear nothing about libgpiod.
if(Q3D_BUILD_PORTS AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(linux)
endif()
