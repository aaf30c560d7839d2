# The Linux transport (spidev + libgpiod), against the target's libgpiod as pkg-config finds
# it: the build machine's natively, the multiarch libgpiod-dev:arm64 / :armhf when cross compiling (the
# toolchain files point pkg-config at the target's .pc files). The libgpiod API changed completely in
# 2.0: the major version picks the code path (Q3D_GPIOD_MAJOR).
find_package(PkgConfig QUIET)
find_package(Threads REQUIRED)
include(GNUInstallDirs)

# What to install for the target: libgpiod-dev natively, libgpiod-dev:ARCH when cross compiling.
set(q3d_gpiod_pkg "libgpiod-dev: ./build.sh deps pi")
if(CMAKE_CROSSCOMPILING)
  set(q3d_deb_arch ${CMAKE_SYSTEM_PROCESSOR})
  if(CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64")
    set(q3d_deb_arch arm64)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
    set(q3d_deb_arch armhf)
  endif()
  set(q3d_gpiod_pkg "libgpiod-dev:${q3d_deb_arch}: ./build.sh deps cross")
endif()
if(NOT PkgConfig_FOUND)
  message(STATUS "q3d: pkg-config not found: q3d_port_linux and q3d-pi are not built (pkg-config, ${q3d_gpiod_pkg})")
  return()
endif()
pkg_check_modules(Q3D_GPIOD QUIET IMPORTED_TARGET libgpiod)
if(NOT Q3D_GPIOD_FOUND)
  message(STATUS "q3d: libgpiod for ${CMAKE_SYSTEM_PROCESSOR} not found by pkg-config: q3d_port_linux and q3d-pi are not built (${q3d_gpiod_pkg})")
  return()
endif()
string(REGEX MATCH "^[0-9]+" Q3D_GPIOD_MAJOR "${Q3D_GPIOD_VERSION}")
set(Q3D_GPIOD_MAJOR ${Q3D_GPIOD_MAJOR} CACHE INTERNAL "libgpiod API major version of the target (tests/panel reads it)")
message(STATUS "q3d: libgpiod ${Q3D_GPIOD_VERSION} (${CMAKE_SYSTEM_PROCESSOR}): building q3d_port_linux (API ${Q3D_GPIOD_MAJOR}.x)")

set(q3d_port_linux_sources src/spidev_bus.cpp src/transfer_plan.cpp src/linux_errors.cpp src/sys_io.cpp src/threaded_bus.cpp
    src/gpiod_lines.cpp)

# q3d_add_port_linux(NAME GPIOD_TARGET MAJOR): the transport compiled against one libgpiod.
function(q3d_add_port_linux name gpiod major)
  add_library(${name} STATIC ${q3d_port_linux_sources})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(${name} PUBLIC q3d_ports Threads::Threads PRIVATE $<BUILD_INTERFACE:${gpiod}>)
  target_compile_definitions(${name} PRIVATE Q3D_GPIOD_MAJOR=${major})
  target_compile_options(${name} PRIVATE -fno-exceptions -fno-rtti)
  q3d_warnings(${name})
endfunction()

q3d_add_port_linux(q3d_port_linux PkgConfig::Q3D_GPIOD ${Q3D_GPIOD_MAJOR})
add_library(q3d::port_linux ALIAS q3d_port_linux)
set_target_properties(q3d_port_linux PROPERTIES EXPORT_NAME port_linux)
# An installed q3d_port_linux links the user's own libgpiod (-lgpiod).
target_link_libraries(q3d_port_linux INTERFACE $<INSTALL_INTERFACE:gpiod>)
if(Q3D_INSTALL)
  install(TARGETS q3d_port_linux EXPORT q3dTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION include)
endif()

# libgpiod 2.x for the tests: an unchanged copy of its library beside the repository (never in it),
# compiled as its README says into a test-only static library. A user's machine uses its own package.
set(Q3D_LIBGPIOD2_DIR "${PROJECT_SOURCE_DIR}/../shared/vendor/libgpiod-2.2.4" CACHE PATH
    "libgpiod 2.x sources (include/gpiod.h, lib/*.c) compiled for the tests only; absent: the 2.x path is not built")
if(Q3D_BUILD_TESTS AND EXISTS "${Q3D_LIBGPIOD2_DIR}/include/gpiod.h")
  enable_language(C)
  file(GLOB q3d_gpiod2_sources CONFIGURE_DEPENDS "${Q3D_LIBGPIOD2_DIR}/lib/*.c")
  add_library(q3d_test_libgpiod2 STATIC ${q3d_gpiod2_sources})
  target_include_directories(q3d_test_libgpiod2 SYSTEM PUBLIC "${Q3D_LIBGPIOD2_DIR}/include"
                             PRIVATE "${Q3D_LIBGPIOD2_DIR}/lib")
  target_compile_definitions(q3d_test_libgpiod2 PRIVATE _GNU_SOURCE GPIOD_VERSION_STR="2.2.4")
  target_compile_options(q3d_test_libgpiod2 PRIVATE -w)  # third-party code: not ours to warn about
  if(Q3D_GPIOD_MAJOR STREQUAL "1")
    q3d_add_port_linux(q3d_port_linux_gpiod2 q3d_test_libgpiod2 2)
  endif()
  message(STATUS "q3d: libgpiod 2.2.4 from ${Q3D_LIBGPIOD2_DIR}: the 2.x path is built and tested")
elseif(Q3D_BUILD_TESTS)
  message(STATUS "q3d: ${Q3D_LIBGPIOD2_DIR} not found: the libgpiod 2.x path is tested only where libgpiod 2.x is installed")
endif()
