# Cortex-M4 with single-precision FPU, hard-float ABI (STM32F411, STM32F405).
set(ARM_CORE cortex-m4f)
set(ARM_CORE_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(ARM_HAS_FPU ON)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
