# Build-level checks: every public header compiles on its own (one translation unit per header, with
# lib/'s warnings as errors and firmware flags), and both ways of consuming q3d work.

file(GLOB_RECURSE Q3D_PUBLIC_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lib/include/q3d/*.hpp)
set(Q3D_HEADER_TUS "")
foreach(header ${Q3D_PUBLIC_HEADERS})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/lib/include ${header})
  string(MAKE_C_IDENTIFIER ${rel} id)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp)
  file(CONFIGURE OUTPUT ${tu} CONTENT "#include \"${rel}\"\n// Included twice: include guards hold.\n#include \"${rel}\"\n")
  list(APPEND Q3D_HEADER_TUS ${tu})
endforeach()
add_library(q3d_header_selfcontained OBJECT ${Q3D_HEADER_TUS})
target_link_libraries(q3d_header_selfcontained PRIVATE q3d::q3d)
target_compile_options(q3d_header_selfcontained PRIVATE -Wall -Wextra -Wconversion -Wshadow -Werror -fno-exceptions -fno-rtti)
add_custom_target(q3d_headers_check ALL DEPENDS q3d_header_selfcontained)

# The consumer projects configure, build and run against this source tree in a scratch folder.
add_test(NAME q3d_build_consumer_add_subdirectory
  COMMAND ${CMAKE_COMMAND} -DQ3D_SOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-subdir
          -DMODE=subdirectory -DGENERATOR=${CMAKE_GENERATOR} -P ${PROJECT_SOURCE_DIR}/tests/consumer/run_consumer.cmake)
add_test(NAME q3d_build_consumer_find_package
  COMMAND ${CMAKE_COMMAND} -DQ3D_SOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-find
          -DMODE=find_package -DGENERATOR=${CMAKE_GENERATOR} -P ${PROJECT_SOURCE_DIR}/tests/consumer/run_consumer.cmake)
set_tests_properties(q3d_build_consumer_add_subdirectory q3d_build_consumer_find_package PROPERTIES TIMEOUT 300)

# The same consumer as Cortex-M0 firmware (add_subdirectory under the arm-none-eabi toolchain): built only.
find_program(Q3D_ARM_GXX arm-none-eabi-g++)
if(Q3D_ARM_GXX)
  add_test(NAME q3d_build_consumer_cortex_m0
    COMMAND ${CMAKE_COMMAND} -DQ3D_SOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-m0
            -DMODE=cross -DTOOLCHAIN=${PROJECT_SOURCE_DIR}/cmake/toolchains/arm-none-eabi-cortex-m0.cmake
            -DGENERATOR=${CMAKE_GENERATOR} -P ${PROJECT_SOURCE_DIR}/tests/consumer/run_consumer.cmake)
  set_tests_properties(q3d_build_consumer_cortex_m0 PROPERTIES TIMEOUT 300)
  # The micro:bit linker script's stack reserve: a link that does not fit the RAM fails (its ASSERT),
  # one that fits runs and measures its stack within the reserve (tests/firmware/check_stack_reserve.sh).
  add_test(NAME q3d_build_stack_reserve
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/firmware/check_stack_reserve.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/stack-reserve)
  set_tests_properties(q3d_build_stack_reserve PROPERTIES TIMEOUT 120
    PASS_REGULAR_EXPRESSION "enforced at link time, measured at run time")
endif()
