# libFuzzer targets: every fuzz_<name>.cpp here becomes q3d_fuzz_<name>, built with clang's
# -fsanitize=fuzzer,address,undefined. run_fuzzers.sh runs each for a bounded time (CI: 30 s each).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzzers need clang: configure with the 'fuzz' preset")
endif()
file(GLOB Q3D_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
# q3d_fuzzers: every fuzz target and nothing else (./build.sh fuzz builds only what it runs).
add_custom_target(q3d_fuzzers)
foreach(src ${Q3D_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "fuzz_" "q3d_fuzz_" target ${name})
  add_executable(${target} ${src})
  add_dependencies(q3d_fuzzers ${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE q3d::q3d)
  if(TARGET q3d_host AND NOT name STREQUAL "fuzz_draw")  # fuzz_draw needs lib/ alone
    target_link_libraries(${target} PRIVATE q3d_host)
  endif()
endforeach()
