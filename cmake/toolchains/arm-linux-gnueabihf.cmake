# Linux on 32-bit ARM with hard float (Raspberry Pi OS 32-bit), Debian's arm-linux-gnueabihf toolchain.
set(Q3D_TRIPLE arm-linux-gnueabihf)
set(CMAKE_SYSTEM_PROCESSOR arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross-common.cmake)
