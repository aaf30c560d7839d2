# Linux on aarch64 (Raspberry Pi OS 64-bit), cross-compiled with Debian's aarch64-linux-gnu toolchain.
set(Q3D_TRIPLE aarch64-linux-gnu)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross-common.cmake)
