cmake_minimum_required(VERSION 3.25)
project(q3d VERSION 0.1.0 LANGUAGES CXX)

# Tests, the host simulator, ports and benchmarks default on only when q3d is the top-level project, so
# firmware can add_subdirectory(q3d) and get the library alone.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(Q3D_IS_TOP ON)
else()
  set(Q3D_IS_TOP OFF)
endif()

option(Q3D_BUILD_TESTS "Build the GoogleTest suite" ${Q3D_IS_TOP})
option(Q3D_BUILD_HOST_SIM "Build q3d-sim, the host simulator" ${Q3D_IS_TOP})
option(Q3D_BUILD_PORTS "Build the panel drivers and transports in ports/" ${Q3D_IS_TOP})
option(Q3D_BUILD_BENCH "Build the Google Benchmark programs" OFF)
option(Q3D_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(Q3D_WARNINGS_AS_ERRORS "Treat warnings in lib/ as errors" OFF)
option(Q3D_BUILD_FIRMWARE_CHECKS "Build the firmware-style check programs in tests/firmware" OFF)
option(Q3D_INSTALL "Generate the install and find_package(q3d) config" ${Q3D_IS_TOP})

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(Q3dWarnings)

add_subdirectory(lib)

# q3d::ports (header-only drivers) always exists; Q3D_BUILD_PORTS adds the Linux transport and q3d-pi.
if(EXISTS ${PROJECT_SOURCE_DIR}/ports/CMakeLists.txt)
  add_subdirectory(ports)
endif()
if(Q3D_BUILD_HOST_SIM AND EXISTS ${PROJECT_SOURCE_DIR}/host_sim/CMakeLists.txt)
  add_subdirectory(host_sim)
endif()
# q3d-pi: the Linux transport (ports/linux) plus the host library (scenes, virtual panel).
if(TARGET q3d_port_linux AND TARGET q3d_host)
  add_subdirectory(ports/linux/q3d-pi)
endif()
if(Q3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(Q3D_BUILD_FIRMWARE_CHECKS)
  add_subdirectory(tests/firmware)
endif()
if(Q3D_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(Q3D_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
