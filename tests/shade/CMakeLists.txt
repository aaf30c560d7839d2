# Shading tests. Lib-level tests need only q3d; the scene-level ones (targets against the
# double reference, bands, formats, views) need the host library.
#   q3d_shade_lighting   the formula at single points: extremes, saturation, the specular table
#   q3d_shade_kernels    span kernels: k = 0 == phong, drift on the longest span, short spans, depth
#   q3d_shade_adaptive   the error bound: choose_k and the measured error of the k it picks
#   q3d_shade_adaptive_arith  the bound's integer helpers (sat_mul, approx_sqrt64, ...) against references
#   q3d_shade_adaptive_whole  level (a)'s quick tests against the full bound they stand in for
#   q3d_shade_linear_diffuse  the 3x3 diffuse form of several directional lights against the per-light form
#   q3d_shade_scenes     the accuracy targets on sphere, torus, teapot, bunny vs the double reference
#   q3d_shade_rows       the combined method along screen rows: k = 0 == phong, k > 0 vs the reference, bands
#   q3d_shade_accuracy_sweep every built-in scene at 3 sizes x 6 shininesses x 2 light sets: phong <= 1 LSB,
#                        adaptive <= budget + 1
#   q3d_shade_scene_slack the level (a) bound's slack per triangle of those scenes
# Random sweeps print their seed; Q3D_SEED=N replays one.
foreach(what lighting kernels adaptive adaptive_arith adaptive_whole linear_diffuse)
  q3d_test(q3d_shade_${what} test_${what}.cpp)
  q3d_warnings(q3d_shade_${what})
endforeach()
if(TARGET q3d_host)
  q3d_test(q3d_shade_scenes test_scenes.cpp)
  target_link_libraries(q3d_shade_scenes PRIVATE q3d_host)
  q3d_test(q3d_shade_rows test_rows.cpp)
  target_link_libraries(q3d_shade_rows PRIVATE q3d_host)
  q3d_warnings(q3d_shade_rows)
  q3d_test(q3d_shade_accuracy_sweep test_accuracy_sweep.cpp)
  target_link_libraries(q3d_shade_accuracy_sweep PRIVATE q3d_host)
  q3d_warnings(q3d_shade_accuracy_sweep)
  q3d_test(q3d_shade_scene_slack test_adaptive_scene_slack.cpp)
  target_link_libraries(q3d_shade_scene_slack PRIVATE q3d_host)
  q3d_warnings(q3d_shade_scene_slack)
endif()

# A program that draws with gouraud only; its symbols must hold no Phong code (per-pixel
# normalisation, pow, the smooth kernels).
add_executable(q3d_shade_gouraud_only gouraud_only.cpp)
target_link_libraries(q3d_shade_gouraud_only PRIVATE q3d::q3d)
q3d_warnings(q3d_shade_gouraud_only)
add_test(NAME q3d_shade_gouraud_links_no_phong
         COMMAND ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:q3d_shade_gouraud_only> -DNM=${CMAKE_NM}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_phong.cmake)

# The two-sided lighting feature bit.
q3d_test(q3d_shade_two_sided test_two_sided.cpp)
q3d_warnings(q3d_shade_two_sided)
