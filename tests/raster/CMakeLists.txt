# Rasterizer, depth, bands, buffer fill and 2D overlay tests (tests/raster/raster_support.hpp: mock target, seeds,
# the independent reference coverage).
set(Q3D_RASTER_TESTS coverage watertight extremes planes bands draw2d fill)
foreach(t ${Q3D_RASTER_TESTS})
  q3d_test(q3d_raster_${t} test_${t}.cpp)
  target_include_directories(q3d_raster_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The lib/ headers these tests instantiate are held to lib/'s warning set here too.
  q3d_warnings(q3d_raster_${t})
endforeach()
