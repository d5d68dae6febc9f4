# Cortex-M core peripherals (SysTick, SCB). Target builds only; the pure arithmetic
# (systick_math.hpp) is header-only and host-tested.
if(MPU6050_ATTITUDE_BARE_METAL AND MPU6050_ATTITUDE_BUILD_FIRMWARE)
    add_library(hal_cortex_m STATIC systick.cpp)
    target_link_libraries(hal_cortex_m PUBLIC mpu6050_attitude::hal PRIVATE mpu6050_attitude_warnings)
endif()
