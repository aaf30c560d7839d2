find_package(GTest)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "the tests need GoogleTest (Debian's libgtest-dev, libgmock-dev): ./build.sh deps test "
    "installs them; or configure with -DQ3D_BUILD_TESTS=OFF")
endif()
include(GoogleTest)

# q3d_test(name sources...): one GoogleTest executable registered with CTest.
function(q3d_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE q3d::q3d GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Each area owns its folder and its CMakeLists.txt.
foreach(area math geometry raster shade sim panel build scene)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
