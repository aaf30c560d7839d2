# Cortex-M0 (ARMv6-M, no FPU, no hardware divide): the strictest firmware target q3d supports.
set(CMAKE_SYSTEM_PROCESSOR cortex-m0)
set(Q3D_CPU_FLAGS "-mcpu=cortex-m0 -mthumb -mfloat-abi=soft")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
