# ports/: panel drivers over the bus contract (header-only, lib/'s rules: no heap, no float, no exceptions)
# and the transports. q3d_ports is what firmware links; q3d_port_linux (spidev + libgpiod) is built only
# when pkg-config finds libgpiod.
add_library(q3d_ports INTERFACE)
add_library(q3d::ports ALIAS q3d_ports)
target_include_directories(q3d_ports INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/mcu/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/mock/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(q3d_ports INTERFACE q3d::q3d)
target_compile_features(q3d_ports INTERFACE cxx_std_17)
if(Q3D_INSTALL)
  foreach(dir include mcu/include mock/include)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/ DESTINATION include)
  endforeach()
endif()

# pkg-config answers for the build machine: a cross build would find the host's libgpiod, so the Linux
# transport is built natively only (on the Pi itself, or a host; see docs/panels.md).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND AND NOT CMAKE_CROSSCOMPILING)
  pkg_check_modules(Q3D_GPIOD IMPORTED_TARGET libgpiod)
endif()
if(Q3D_GPIOD_FOUND AND TARGET PkgConfig::Q3D_GPIOD)
  # The libgpiod API changed completely in 2.0: detect the major version at configure time.
  string(REGEX MATCH "^[0-9]+" Q3D_GPIOD_MAJOR "${Q3D_GPIOD_VERSION}")
  message(STATUS "q3d: libgpiod ${Q3D_GPIOD_VERSION} found: building q3d_port_linux (API ${Q3D_GPIOD_MAJOR}.x)")
  add_library(q3d_port_linux STATIC
    linux/src/spidev_bus.cpp
    linux/src/transfer_plan.cpp
    linux/src/linux_errors.cpp
    linux/src/sys_io.cpp
    linux/src/gpiod_lines.cpp)
  add_library(q3d::port_linux ALIAS q3d_port_linux)
  target_include_directories(q3d_port_linux PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/linux/include)
  target_link_libraries(q3d_port_linux PUBLIC q3d_ports PRIVATE PkgConfig::Q3D_GPIOD)
  target_compile_definitions(q3d_port_linux PRIVATE Q3D_GPIOD_MAJOR=${Q3D_GPIOD_MAJOR})
  target_compile_options(q3d_port_linux PRIVATE -fno-exceptions -fno-rtti)
  q3d_warnings(q3d_port_linux)
else()
  message(STATUS "q3d: libgpiod not found by pkg-config: q3d_port_linux is not built (apt-get install libgpiod-dev)")
endif()
