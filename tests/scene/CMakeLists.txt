# The front door: framing (geometry/fit.hpp), the built-in meshes, the scene object.
foreach(t test_fit test_meshes)
  string(REPLACE "test_" "q3d_scene_" exe ${t})
  q3d_test(${exe} ${t}.cpp)
  q3d_warnings(${exe})
endforeach()
