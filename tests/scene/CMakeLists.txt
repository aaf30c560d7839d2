# The front door: framing (geometry/fit.hpp), the built-in meshes, the scene object, and the checks
# every draw makes (shade/draw_checks.hpp: no write outside the target, whatever the input).
foreach(t test_fit test_meshes test_scene test_scene_memory test_draw_safety test_lod)
  string(REPLACE "test_" "q3d_scene_" exe ${t})
  q3d_test(${exe} ${t}.cpp)
  q3d_warnings(${exe})
endforeach()
