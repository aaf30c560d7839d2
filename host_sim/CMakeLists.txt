# The host simulator: the library q3d_host (everything outside cli/) and the q3d-sim executable (cli/).
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(STB IMPORTED_TARGET stb)
endif()
find_path(Q3D_STB_IMAGE_WRITE stb_image_write.h PATH_SUFFIXES stb)
if(NOT STB_FOUND OR NOT Q3D_STB_IMAGE_WRITE)
  message(FATAL_ERROR
    "q3d-sim needs stb_image_write.h and libstb from Debian's libstb-dev: apt-get install libstb-dev "
    "(or configure with -DQ3D_BUILD_HOST_SIM=OFF)")
endif()

file(GLOB_RECURSE Q3D_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER Q3D_HOST_SOURCES EXCLUDE REGEX "/cli/")
file(GLOB Q3D_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)

add_library(q3d_host STATIC ${Q3D_HOST_SOURCES})
target_include_directories(q3d_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(q3d_host PUBLIC q3d::q3d PkgConfig::STB)
if(TARGET q3d_ports)
  target_link_libraries(q3d_host PUBLIC q3d_ports)
endif()
target_compile_definitions(q3d_host PUBLIC Q3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(q3d-sim ${Q3D_CLI_SOURCES})
target_link_libraries(q3d-sim PRIVATE q3d_host)
install(TARGETS q3d-sim RUNTIME DESTINATION bin)
