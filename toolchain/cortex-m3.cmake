# Cortex-M3, no FPU (STM32F103, STM32F100): floats are soft-float library calls.
set(ARM_CORE cortex-m3)
set(ARM_CORE_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(ARM_HAS_FPU OFF)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
