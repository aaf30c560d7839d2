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

if(Q3D_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS q3d EXPORT q3dTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY include/q3d DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT q3dTargets NAMESPACE q3d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/q3d)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/q3dConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/q3dConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/q3d)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/q3dConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/q3dConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/q3dConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/q3d)
endif()
