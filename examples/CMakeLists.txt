# Examples: hello (the README's first program, host only) and examples/firmware (a bare-metal ST7789
# firmware for the Cortex-M presets, and its host twin that prints the CRC the board must print).
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_executable(q3d_hello hello.cpp)
  target_link_libraries(q3d_hello PRIVATE q3d::q3d)
  q3d_warnings(q3d_hello)
  if(Q3D_BUILD_TESTS)
    add_test(NAME q3d_example_hello COMMAND q3d_hello)
    set_tests_properties(q3d_example_hello PROPERTIES PASS_REGULAR_EXPRESSION "hello: [0-9]+ of 57600 pixels lit")
  endif()
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/firmware/CMakeLists.txt)
  add_subdirectory(firmware)
endif()
