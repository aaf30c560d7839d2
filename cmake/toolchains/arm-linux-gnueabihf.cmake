# Linux on arm (Raspberry Pi OS and similar), cross-compiled with Debian's arm-linux-gnueabihf toolchain.
# Programs built here run on this machine under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
find_program(Q3D_QEMU qemu-arm)
if(Q3D_QEMU)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${Q3D_QEMU} -L /usr/arm-linux-gnueabihf)
endif()
