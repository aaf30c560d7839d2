# cmake -P script: configure, build and run tests/consumer against Q3D_SOURCE in WORK, as MODE.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK})
set(consumer_src ${Q3D_SOURCE}/tests/consumer)
if(MODE STREQUAL "find_package")
  run(${CMAKE_COMMAND} -S ${Q3D_SOURCE} -B ${WORK}/q3d -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
      -DQ3D_BUILD_TESTS=OFF -DQ3D_BUILD_HOST_SIM=OFF -DQ3D_BUILD_PORTS=OFF -DQ3D_BUILD_BENCH=OFF -DQ3D_INSTALL=ON)
  run(${CMAKE_COMMAND} --build ${WORK}/q3d)
  run(${CMAKE_COMMAND} --install ${WORK}/q3d --prefix ${WORK}/prefix)
  run(${CMAKE_COMMAND} -S ${consumer_src} -B ${WORK}/consumer -G ${GENERATOR}
      -DQ3D_CONSUME=find_package -DCMAKE_PREFIX_PATH=${WORK}/prefix)
elseif(MODE STREQUAL "cross")
  # add_subdirectory(q3d) from a bare-metal project with TOOLCHAIN (a file of cmake/toolchains/).
  run(${CMAKE_COMMAND} -S ${consumer_src} -B ${WORK}/consumer -G ${GENERATOR} -DCMAKE_BUILD_TYPE=MinSizeRel
      -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DQ3D_CONSUME=subdirectory -DQ3D_SOURCE=${Q3D_SOURCE})
else()
  run(${CMAKE_COMMAND} -S ${consumer_src} -B ${WORK}/consumer -G ${GENERATOR}
      -DQ3D_CONSUME=subdirectory -DQ3D_SOURCE=${Q3D_SOURCE})
endif()
run(${CMAKE_COMMAND} --build ${WORK}/consumer)
if(NOT MODE STREQUAL "cross")
  run(${WORK}/consumer/consumer)
endif()
