# q3d-pi: the Raspberry Pi program (./build.sh pi). Built where the Linux transport is (the target's
# libgpiod found) and the host library is (its scenes, mesh loaders and the virtual panel for --dry-run).
set(q3d_pi_sources main.cpp options.cpp boards.cpp frame_source.cpp wires.cpp run.cpp)

# q3d_add_pi(NAME PORT_LIBRARY): q3d-pi linked against one build of the transport.
function(q3d_add_pi name port)
  add_executable(${name} ${q3d_pi_sources})
  target_link_libraries(${name} PRIVATE ${port} q3d_host)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wconversion -Wshadow)
endfunction()

q3d_add_pi(q3d-pi q3d_port_linux)
install(TARGETS q3d-pi RUNTIME DESTINATION bin)
# The same program over the libgpiod 2.x test library (ports/linux/CMakeLists.txt): the 2.x path links.
if(TARGET q3d_port_linux_gpiod2)
  q3d_add_pi(q3d-pi-gpiod2 q3d_port_linux_gpiod2)
  target_link_libraries(q3d-pi-gpiod2 PRIVATE q3d_test_libgpiod2)
endif()
