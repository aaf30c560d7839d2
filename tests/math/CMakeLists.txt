# The math core's tests: exhaustive over 16-bit inputs, boundary sets and seeded sweeps
# (env Q3D_SEED replays a sweep), plus q3d_math_report, which prints docs/fixed-point.md's table.

# The measurements shared by the tests and the report.
add_library(q3d_math_measure STATIC measure.cpp)
target_link_libraries(q3d_math_measure PUBLIC q3d::q3d)
target_include_directories(q3d_math_measure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
q3d_warnings(q3d_math_measure)

foreach(what fixed vecmat isqrt recip rsqrt normalize trig pow rotation clamp intdiv crc32)
  q3d_test(q3d_math_${what} test_${what}.cpp)
  target_link_libraries(q3d_math_${what} PRIVATE q3d_math_measure)
  q3d_warnings(q3d_math_${what})
endforeach()

add_executable(q3d_math_report math_report.cpp)
target_link_libraries(q3d_math_report PRIVATE q3d_math_measure)
q3d_warnings(q3d_math_report)
