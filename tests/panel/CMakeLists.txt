# Panel drivers, the bus contract, the virtual panel and the Linux transport.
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
  q3d_test(q3d_panel_linux test_linux_transport.cpp test_gpio_real.cpp test_threaded_bus.cpp)
  target_link_libraries(q3d_panel_linux PRIVATE q3d_port_linux)

  # The GPIO line logic over recording doubles of libgpiod, one per API version, each compiled against
  # that version's header: the system's for its own major version, the 2.2.4 copy for 2.x on 1.6 systems.
  set(q3d_linux_src ${PROJECT_SOURCE_DIR}/ports/linux/src)
  function(q3d_gpio_double name major header_dir)
    q3d_test(${name} test_gpio_lines.cpp fake_gpiod.cpp fake_gpiod_v${major}.cpp ${q3d_linux_src}/gpiod_lines.cpp
             ${q3d_linux_src}/linux_errors.cpp ${q3d_linux_src}/spidev_bus.cpp ${q3d_linux_src}/transfer_plan.cpp)
    target_include_directories(${name} BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/ports/linux/include ${header_dir})
    target_link_libraries(${name} PRIVATE q3d_ports)
    target_compile_definitions(${name} PRIVATE Q3D_GPIOD_MAJOR=${major})
  endfunction()
  set(q3d_gpiod2_include "${Q3D_LIBGPIOD2_DIR}/include")
  if(Q3D_GPIOD_MAJOR STREQUAL "1")
    q3d_gpio_double(q3d_panel_gpio_v1 1 "")
    if(TARGET q3d_test_libgpiod2)
      q3d_gpio_double(q3d_panel_gpio_v2 2 ${q3d_gpiod2_include})
    endif()
  else()
    q3d_gpio_double(q3d_panel_gpio_v2 2 "")
    message(STATUS "q3d: the system's libgpiod is 2.x: the 1.6 double (q3d_panel_gpio_v1) needs a 1.6 header and is not built")
  endif()
  # The real libgpiod 2.x (the 2.2.4 test library): its own error paths, no hardware needed.
  if(TARGET q3d_port_linux_gpiod2)
    q3d_test(q3d_panel_gpio_real2 test_gpio_real.cpp)
    target_link_libraries(q3d_panel_gpio_real2 PRIVATE q3d_port_linux_gpiod2 q3d_test_libgpiod2)
  endif()
endif()

# q3d-pi: --dry-run glass equal to q3d-sim's, its messages, a clean stop on SIGTERM.
if(TARGET q3d-pi AND TARGET q3d-sim)
  add_test(NAME q3d_pi_dry_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_pi.sh $<TARGET_FILE:q3d-pi>
           $<TARGET_FILE:q3d-sim> ${CMAKE_CURRENT_BINARY_DIR}/pi-check)
  set_tests_properties(q3d_pi_dry_run PROPERTIES TIMEOUT 300)
endif()
