# Shared by the Linux cross toolchain files: set Q3D_TRIPLE and CMAKE_SYSTEM_PROCESSOR, then include this.
# Programs built here run on this machine under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${Q3D_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${Q3D_TRIPLE}-g++)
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
find_program(Q3D_QEMU qemu-${CMAKE_SYSTEM_PROCESSOR})
if(Q3D_QEMU)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${Q3D_QEMU} -L /usr/${Q3D_TRIPLE})
endif()
