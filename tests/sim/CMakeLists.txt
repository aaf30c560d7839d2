# tests/sim: the host simulator - argument parsing, images, loaders, fitting, scenes, meshc, goldens and
# the q3d-sim command line itself.
if(NOT TARGET q3d_host)
  return()
endif()

function(q3d_sim_test name)
  q3d_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE q3d_host)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

q3d_sim_test(q3d_sim_args test_args.cpp ${PROJECT_SOURCE_DIR}/apps/q3d-sim/args.cpp)
target_include_directories(q3d_sim_args PRIVATE ${PROJECT_SOURCE_DIR}/apps)
q3d_sim_test(q3d_sim_image test_image.cpp)
q3d_sim_test(q3d_sim_obj test_obj.cpp)
q3d_sim_test(q3d_sim_stl test_stl.cpp)
q3d_sim_test(q3d_sim_random_inputs test_random_inputs.cpp)
q3d_sim_test(q3d_sim_fit test_fit.cpp test_triangulate.cpp)
q3d_sim_test(q3d_sim_scenes test_scenes.cpp)

# meshc: generate headers at build time with the built q3d-sim, compile them into a firmware-style
# translation unit (no exceptions, no RTTI, lib/ warnings), and check the result against the simulator.
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(OUTPUT ${gen}/teapot_flash.hpp ${gen}/bunny_flash.hpp ${gen}/bunny_lod.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND q3d-sim meshc --scene teapot --name teapot_flash -o ${gen}/teapot_flash.hpp --quiet
  COMMAND q3d-sim meshc ${PROJECT_SOURCE_DIR}/host_sim/assets/bunny.obj --name bunny_flash
          -o ${gen}/bunny_flash.hpp --quiet
  COMMAND q3d-sim meshc ${PROJECT_SOURCE_DIR}/host_sim/assets/bunny.obj --lods 3 --name bunny_lod
          -o ${gen}/bunny_lod.hpp --quiet
  DEPENDS q3d-sim ${PROJECT_SOURCE_DIR}/host_sim/assets/bunny.obj
  COMMENT "meshc: generating firmware mesh headers")
add_library(q3d_sim_firmware_meshes STATIC firmware_meshes.cpp ${gen}/teapot_flash.hpp ${gen}/bunny_flash.hpp
  ${gen}/bunny_lod.hpp)
target_include_directories(q3d_sim_firmware_meshes PRIVATE ${gen})
target_link_libraries(q3d_sim_firmware_meshes PRIVATE q3d::q3d)
target_compile_options(q3d_sim_firmware_meshes PRIVATE -fno-exceptions -fno-rtti)
q3d_warnings(q3d_sim_firmware_meshes)
q3d_sim_test(q3d_sim_meshc test_meshc.cpp)
target_link_libraries(q3d_sim_meshc PRIVATE q3d_sim_firmware_meshes)
target_compile_definitions(q3d_sim_meshc PRIVATE Q3D_BUNNY_OBJ="${PROJECT_SOURCE_DIR}/host_sim/assets/bunny.obj")

# Golden hashes of the default scenes' renders (update: see the top of golden.txt).
q3d_sim_test(q3d_sim_golden test_golden.cpp)
target_compile_definitions(q3d_sim_golden PRIVATE Q3D_GOLDEN_FILE="${CMAKE_CURRENT_SOURCE_DIR}/golden.txt")

# The command line, run as a user would: the built q3d-sim in a scratch folder.
q3d_sim_test(q3d_sim_cli test_cli.cpp)
add_dependencies(q3d_sim_cli q3d-sim)
target_compile_definitions(q3d_sim_cli PRIVATE Q3D_SIM_EXE="$<TARGET_FILE:q3d-sim>"
  Q3D_SIM_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/cli-scratch")

# Random extreme scenes through every shading mode (UBSan in the sanitize preset fails on any overflow).
q3d_sim_test(q3d_sim_extreme_scenes test_extreme_scenes.cpp)

# Loader details (Latin-1 names, CR line ends, STL count 0, trailing NUL, reserved names, huge normals).
q3d_sim_test(q3d_sim_loader_details test_loader_details.cpp)

# The viewer's camera: unit-independent framing, planar meshes, --cull auto, blank frames explained.
q3d_sim_test(q3d_sim_framing test_framing.cpp)

# Mesh files through assimp: every format renders or is refused with the file's name and the reason
# (the FBX / 3DS files are written by assimp's exporter in the test).
find_package(assimp CONFIG REQUIRED)
q3d_sim_test(q3d_sim_formats test_formats.cpp)
target_link_libraries(q3d_sim_formats PRIVATE assimp::assimp)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/formats-scratch)
target_compile_definitions(q3d_sim_formats PRIVATE Q3D_FORMATS_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/formats-scratch")

# Simplification, vertex-cache order and levels of detail (meshoptimizer), with the PSNR they cost.
q3d_sim_test(q3d_sim_simplify test_simplify.cpp)
