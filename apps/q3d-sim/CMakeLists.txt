# q3d-sim: the host simulator's command line (render, animate, meshc, diff, tradeoff, panel), one file
# per subcommand over the host library.
file(GLOB q3d_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(q3d-sim ${q3d_sim_sources})
target_link_libraries(q3d-sim PRIVATE q3d_host)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(q3d-sim PRIVATE -Wall -Wextra -Wconversion -Wshadow)
endif()
install(TARGETS q3d-sim RUNTIME DESTINATION bin)
