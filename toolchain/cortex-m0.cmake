# Cortex-M0 / ARMv6-M, no FPU and no 32x32->64 multiply. Runs unchanged on the Cortex-M3 QEMU
# board (stm32vldiscovery), which executes the same instruction stream.
set(ARM_CORE cortex-m0)
set(ARM_CORE_FLAGS "-mcpu=cortex-m0 -mthumb -mfloat-abi=soft")
set(ARM_HAS_FPU OFF)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
