# Cross build for 32-bit Arm Linux with hardware float (Raspberry Pi OS 32-bit, ARMv7), with
# Debian's g++-arm-linux-gnueabihf. A hosted build, not firmware (see linux-aarch64.cmake).
set(LINUX_CROSS_TRIPLE arm-linux-gnueabihf)
set(CMAKE_SYSTEM_PROCESSOR arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
