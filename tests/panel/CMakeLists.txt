# Panel drivers, the bus contract, the virtual panel and the Linux transport (issue 6).
if(NOT TARGET q3d_ports OR NOT TARGET q3d_host)
  message(STATUS "q3d: tests/panel needs ports and host_sim: skipped")
  return()
endif()

q3d_test(q3d_panel_driver test_golden.cpp test_driver.cpp test_mcu_hal.cpp test_double_buffer.cpp ports_header_check.cpp)
target_link_libraries(q3d_panel_driver PRIVATE q3d_ports q3d_host)
target_compile_definitions(q3d_panel_driver PRIVATE Q3D_PANEL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# The ports headers hold lib/'s rules: this file compiles them all without exceptions or RTTI, warnings
# as errors.
set_source_files_properties(ports_header_check.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-exceptions;-fno-rtti;-Wall;-Wextra;-Wconversion;-Wshadow;-Werror")

q3d_test(q3d_panel_virtual test_virtual_panel.cpp)
target_link_libraries(q3d_panel_virtual PRIVATE q3d_ports q3d_host)

q3d_test(q3d_panel_end_to_end test_end_to_end.cpp test_partial.cpp test_scene_to_glass.cpp)
target_link_libraries(q3d_panel_end_to_end PRIVATE q3d_ports q3d_host)

if(TARGET q3d_port_linux)
  q3d_test(q3d_panel_linux test_linux_transport.cpp)
  target_link_libraries(q3d_panel_linux PRIVATE q3d_port_linux)
endif()
