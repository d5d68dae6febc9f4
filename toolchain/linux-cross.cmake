# Base toolchain file for a Linux cross build with a Debian cross compiler: the per-architecture
# files (linux-aarch64.cmake, linux-armhf.cmake) set LINUX_CROSS_TRIPLE and include this one.
# Libraries come from Debian's multiarch folders (zlib1g-dev:arm64 installs
# /usr/lib/aarch64-linux-gnu/libz.so), headers-only packages from /usr/include.
if(NOT DEFINED LINUX_CROSS_TRIPLE)
    message(FATAL_ERROR "Use toolchain/linux-aarch64.cmake or linux-armhf.cmake, not the base file")
endif()
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${LINUX_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${LINUX_CROSS_TRIPLE}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${LINUX_CROSS_TRIPLE})

# Search the target's files only (never the build machine's x86-64 libraries); programs are the
# build machine's.
set(CMAKE_FIND_ROOT_PATH /usr/${LINUX_CROSS_TRIPLE} /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
