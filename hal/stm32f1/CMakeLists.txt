# STM32F1 register-level drivers (clock tree, GPIO, I2C1). Target builds only; the pure parts
# (rcc.hpp helpers) are header-only and host-tested.
if(MPU6050_ATTITUDE_BARE_METAL AND MPU6050_ATTITUDE_BUILD_FIRMWARE)
    file(GLOB hal_stm32f1_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    add_library(hal_stm32f1 STATIC ${hal_stm32f1_sources})
    target_link_libraries(hal_stm32f1 PUBLIC mpu6050_attitude::hal PRIVATE mpu6050_attitude_warnings)
endif()
