# The firmware-linkable core: no float, no heap, no exceptions, no RTTI, no iostream.
file(GLOB_RECURSE Q3D_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE Q3D_LIB_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/q3d/*.hpp)

add_library(q3d ${Q3D_LIB_SOURCES} ${Q3D_LIB_HEADERS})
add_library(q3d::q3d ALIAS q3d)
target_compile_features(q3d PUBLIC cxx_std_17)
target_include_directories(q3d PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
set_target_properties(q3d PROPERTIES CXX_EXTENSIONS OFF)
q3d_warnings(q3d)
