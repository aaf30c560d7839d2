# Geometry pipeline tests: conventions, matrices, clipping, normals, the draw loop.
set(Q3D_GEOMETRY_TESTS
  test_wide test_camera test_projection test_transform test_clip test_viewport test_normals test_pipeline
  test_watertight test_conventions test_band_frame test_vertex_normal test_flat_normal test_wide_newton)
foreach(t ${Q3D_GEOMETRY_TESTS})
  string(REPLACE "test_" "q3d_geometry_" exe ${t})
  q3d_test(${exe} ${t}.cpp)
  # The lib/ headers these tests instantiate are held to lib/'s warning set here too.
  q3d_warnings(${exe})
endforeach()
