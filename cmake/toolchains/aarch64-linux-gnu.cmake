# Linux on aarch64 (Raspberry Pi OS and similar), cross-compiled with Debian's aarch64-linux-gnu toolchain.
# Programs built here run on this machine under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
find_program(Q3D_QEMU qemu-aarch64)
if(Q3D_QEMU)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${Q3D_QEMU} -L /usr/aarch64-linux-gnu)
endif()
