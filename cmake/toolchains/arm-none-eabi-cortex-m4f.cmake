# Cortex-M4F (ARMv7E-M with a single-precision FPU). q3d uses no floating point, but firmware that links
# it usually runs with the hard-float ABI, so the library is built for it too.
set(CMAKE_SYSTEM_PROCESSOR cortex-m4)
set(Q3D_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
