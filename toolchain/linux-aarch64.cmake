# Cross build for 64-bit Arm Linux (Raspberry Pi 3/4/5 with a 64-bit OS), with Debian's
# g++-aarch64-linux-gnu. A hosted build, not firmware: the libraries, hal/linux and the host
# HALs; the board images are for bare-metal targets only (MPU6050_ATTITUDE_BARE_METAL).
set(LINUX_CROSS_TRIPLE aarch64-linux-gnu)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
