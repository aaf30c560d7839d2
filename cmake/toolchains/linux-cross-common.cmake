# Shared by the Linux cross toolchain files: set Q3D_TRIPLE and CMAKE_SYSTEM_PROCESSOR, then include this.
# Programs built here run on this machine under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${Q3D_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${Q3D_TRIPLE}-g++)
# GCC contracts a * b + c into one fused instruction on ARM by default, x86-64 (no FMA in its baseline)
# never: the host code's double arithmetic (the simulator's scene set-up that q3d-pi uses) rounds the
# same on every machine only without contraction.
set(CMAKE_C_FLAGS_INIT "-ffp-contract=off")
set(CMAKE_CXX_FLAGS_INIT "-ffp-contract=off")
# Target libraries come from two places: the cross toolchain's own tree (/usr/TRIPLE) and Debian's
# multiarch packages (libgpiod-dev:arm64, libstb-dev:armhf, libgtest-dev:arm64 under /usr/lib/TRIPLE),
# so "/" is a root too; CMAKE_LIBRARY_ARCHITECTURE keeps the searches in the target's lib/TRIPLE.
set(CMAKE_FIND_ROOT_PATH /usr/${Q3D_TRIPLE} /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# pkg-config answers for the target, never the build machine: only the target's multiarch .pc files.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${Q3D_TRIPLE}/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")
# The guest's libraries: the multiarch root when Debian's libc6:ARCH is installed (it comes with the
# multiarch -dev packages, and the programs link their libraries from there), else the cross tree.
# (qemu-user 7.2 with the cross tree's loader hangs in pthread_create: q3d-pi's sending thread.)
find_program(Q3D_QEMU qemu-${CMAKE_SYSTEM_PROCESSOR})
if(EXISTS /usr/lib/${Q3D_TRIPLE}/libc.so.6)
  set(Q3D_QEMU_ROOT /)
else()
  set(Q3D_QEMU_ROOT /usr/${Q3D_TRIPLE})
endif()
if(Q3D_QEMU)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${Q3D_QEMU} -L ${Q3D_QEMU_ROOT})
endif()
