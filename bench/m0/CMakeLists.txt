# The Cortex-M benchmark's programs (./build.sh m0-bench runs bench/m0/run.sh, which configures this
# folder for cortex-m0, cortex-m4f and the host with Q3D_BUILD_M0_BENCH=ON).
#   m0bench_<mode>       one program per shading mode (flat gouraud phong combined adaptive): only that
#                        mode's kernel is linked, so its code size is the mode's
#   m0bench_all          all five modes chosen at run time (the size table), features fixed
#   m0bench_all_features all five modes and all 16 feature sets chosen at run time (shade::with_features)
# Q3D_M0_BENCH_HW_DIVIDE (Cortex-M0 builds only): link divider_model.S, the instruction-count model of
# ports/mcu's RP2040 divider hook (run.sh's cortex-m0+hwdiv rows).
# Q3D_M0_BENCH_MESHES: the folder holding m0_bunny.hpp, m0_teapot.hpp, m0_sphere.hpp, m0_icosphere.hpp
# (q3d-sim meshc).
set(Q3D_M0_BENCH_MESHES "" CACHE PATH "folder with the meshc headers m0_bunny/teapot/sphere.hpp")
if(NOT EXISTS "${Q3D_M0_BENCH_MESHES}/m0_icosphere.hpp")
  message(FATAL_ERROR "Q3D_M0_BENCH_MESHES='${Q3D_M0_BENCH_MESHES}' has no m0_icosphere.hpp (bench/m0/run.sh makes them)")
endif()
set(Q3D_M0_BENCH_DEFINES "" CACHE STRING "extra compile definitions of the programs (profile.sh: one row)")
option(Q3D_M0_BENCH_HW_DIVIDE "link the RP2040 divider hook's instruction-count model (divider_model.S)" OFF)
if(Q3D_M0_BENCH_HW_DIVIDE)
  enable_language(ASM)
endif()
option(Q3D_M0_BENCH_TRADE_ROWS "also the full-frame trade rows (combined k 1..6, adaptive 0.5..8 LSB)" ON)

# M0_BENCH_MODE of each program (bench_modes.hpp): the index, but all_features is "all" (5) with the
# features picked at run time, and rows_combined is 6.
set(m0bench_modes flat gouraud phong combined adaptive all all_features rows_combined)
foreach(index RANGE 7)
  list(GET m0bench_modes ${index} name)
  set(target m0bench_${name})
  add_executable(${target} m0_bench.cpp)
  target_link_libraries(${target} PRIVATE q3d::q3d)
  target_include_directories(${target} PRIVATE ${Q3D_M0_BENCH_MESHES} ${PROJECT_SOURCE_DIR}/tests/firmware)
  if(index LESS 6)
    target_compile_definitions(${target} PRIVATE M0_BENCH_MODE=${index})
  elseif(index EQUAL 6)
    target_compile_definitions(${target} PRIVATE M0_BENCH_MODE=5 M0_BENCH_RUNTIME_FEATURES)
  else()
    target_compile_definitions(${target} PRIVATE M0_BENCH_MODE=6)
  endif()
  if(Q3D_M0_BENCH_TRADE_ROWS)
    target_compile_definitions(${target} PRIVATE M0_BENCH_TRADE_ROWS)
  endif()
  if(Q3D_M0_BENCH_DEFINES)
    target_compile_definitions(${target} PRIVATE ${Q3D_M0_BENCH_DEFINES})
  endif()
  q3d_warnings(${target})
  if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
    # MPS2 memory map (qemu mps2-an385 for the M0 code, mps2-an386 for the M4F): 4 MiB flash, 4 MiB RAM.
    q3d_baremetal(${target} mps2-an386)
    if(Q3D_M0_BENCH_HW_DIVIDE)
      target_sources(${target} PRIVATE divider_model.S)
    endif()
  endif()
endforeach()
