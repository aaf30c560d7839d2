# Google Benchmark programs: each bench/bench_<area>.cpp becomes its own executable bench_<area>,
# linked with q3d::q3d and benchmark::benchmark, plus q3d_host (host_sim/) and q3d_ports (ports/)
# when those targets exist. A bench that includes host_sim or ports headers is skipped, with a
# message, when the target it needs is not built (e.g. -DQ3D_BUILD_HOST_SIM=OFF).
# Build with -DQ3D_BUILD_BENCH=ON in a Release (or RelWithDebInfo) tree for meaningful figures.
find_package(benchmark REQUIRED)

file(GLOB Q3D_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${Q3D_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  file(READ ${src} text)
  # host_sim headers are included by their sub-folder (render/, scenes/, mesh_io/, ...).
  string(REGEX MATCH "#include \"(render|scenes|mesh_io|image|reference|panel|cli)/" needs_host "${text}")
  string(REGEX MATCH "#include \"q3d/ports/" needs_ports "${text}")
  if((needs_host AND NOT TARGET q3d_host) OR (needs_ports AND NOT TARGET q3d_ports))
    message(STATUS "q3d: skipping ${name} (needs q3d_host or q3d_ports, not built)")
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE q3d::q3d benchmark::benchmark)
  foreach(optional q3d_host q3d_ports)
    if(TARGET ${optional})
      target_link_libraries(${name} PRIVATE ${optional})
    endif()
  endforeach()
endforeach()
