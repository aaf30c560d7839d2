# apps/: the programs. Each is a thin command line over the host library q3d_host (host_sim/), which sits
# over lib/ and ports/; nothing below apps/ includes from here.
#   q3d-sim  the host simulator (q3d_host alone)
#   q3d-pi   the Raspberry Pi panel program (q3d_host plus the Linux transport q3d_port_linux)
if(NOT TARGET q3d_host)
  return()
endif()
add_subdirectory(q3d-sim)
if(TARGET q3d_port_linux)
  add_subdirectory(q3d-pi)
endif()
