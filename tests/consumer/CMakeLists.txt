# A tiny firmware-like project that consumes q3d the two supported ways:
#   -DQ3D_CONSUME=subdirectory -DQ3D_SOURCE=<q3d checkout>   add_subdirectory(q3d): the library alone
#   -DQ3D_CONSUME=find_package -DCMAKE_PREFIX_PATH=<prefix>  an installed q3d
cmake_minimum_required(VERSION 3.25)
project(q3d_consumer LANGUAGES CXX)

if(Q3D_CONSUME STREQUAL "subdirectory")
  add_subdirectory(${Q3D_SOURCE} q3d)
  # As a subproject q3d must bring only the library: no tests, simulator or ports.
  foreach(t q3d-sim q3d_host q3d_ports gtest)
    if(TARGET ${t})
      message(FATAL_ERROR "q3d as a subproject defined ${t}; only q3d::q3d was expected")
    endif()
  endforeach()
elseif(Q3D_CONSUME STREQUAL "find_package")
  find_package(q3d 0.1 REQUIRED CONFIG)
else()
  message(FATAL_ERROR "set Q3D_CONSUME to subdirectory or find_package")
endif()

add_executable(consumer main.cpp library_calls.cpp)
target_link_libraries(consumer PRIVATE q3d::q3d)
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  target_link_options(consumer PRIVATE --specs=nosys.specs)  # a bare-metal consumer: built, not run
endif()
