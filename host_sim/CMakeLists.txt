# The host library q3d_host: scenes, mesh loaders, the reference renderer, the virtual panel and image
# output, shared by the programs in apps/ (q3d-sim, q3d-pi), the tests and the benchmarks.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(STB IMPORTED_TARGET stb)
endif()
find_path(Q3D_STB_IMAGE_WRITE stb_image_write.h PATH_SUFFIXES stb)
if(NOT STB_FOUND OR NOT Q3D_STB_IMAGE_WRITE)
  message(FATAL_ERROR
    "the host library and q3d-sim need stb_image_write.h and libstb from Debian's libstb-dev: "
    "./build.sh deps demo installs it (or configure with -DQ3D_BUILD_HOST_SIM=OFF)")
endif()

# Mesh files of every format through assimp; simplification, vertex cache order and levels of detail
# through meshoptimizer (host side only: lib/ never sees either).
find_package(assimp CONFIG QUIET)
find_package(meshoptimizer CONFIG QUIET)
if(NOT assimp_FOUND OR NOT meshoptimizer_FOUND)
  message(FATAL_ERROR
    "q3d-sim needs assimp and meshoptimizer from Debian's libassimp-dev and libmeshoptimizer-dev: "
    "apt-get install libassimp-dev libmeshoptimizer-dev (for a cross build, the packages of the target "
    "architecture, e.g. libassimp-dev:arm64; or configure with -DQ3D_BUILD_HOST_SIM=OFF)")
endif()

file(GLOB_RECURSE Q3D_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# Assets are embedded at build time (assets/embed.cmake) so an installed q3d-sim is self-contained.
set(Q3D_ASSET_DIR ${CMAKE_CURRENT_BINARY_DIR}/assets)
set(Q3D_ASSET_SOURCES)
foreach(asset bunny.obj)
  string(MAKE_C_IDENTIFIER "${asset}" symbol)
  set(out ${Q3D_ASSET_DIR}/${symbol}.cpp)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/assets/${asset} -DOUT=${out} -DSYMBOL=${symbol}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/assets/embed.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assets/${asset} ${CMAKE_CURRENT_SOURCE_DIR}/assets/embed.cmake
    COMMENT "Embedding asset ${asset}")
  list(APPEND Q3D_ASSET_SOURCES ${out})
endforeach()

add_library(q3d_host STATIC ${Q3D_HOST_SOURCES} ${Q3D_ASSET_SOURCES})
target_include_directories(q3d_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(q3d_host PUBLIC q3d::q3d PkgConfig::STB PRIVATE assimp::assimp meshoptimizer::meshoptimizer)
if(TARGET q3d_ports)
  target_link_libraries(q3d_host PUBLIC q3d_ports)
endif()
target_compile_definitions(q3d_host PUBLIC Q3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(Q3D_BUILD_FUZZERS)
  # The loaders are what the fuzzers explore: give libFuzzer their coverage and sanitize them too.
  target_compile_options(q3d_host PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  # Whatever links the instrumented library (q3d-sim too) needs the sanitizer runtimes.
  target_link_options(q3d_host INTERFACE -fsanitize=address,undefined)
endif()

# The host code keeps lib/'s warning set too (as warnings: -Werror stays a lib/ rule).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(q3d_host PRIVATE -Wall -Wextra -Wconversion -Wshadow)
endif()
