# hal/linux: the HAL over a Linux host: an I2C master over i2c-dev (/dev/i2c-N, I2C_RDWR) and the
# CLOCK_MONOTONIC clock, for `imu-sim live` on a Raspberry Pi or any Linux board with I2C. Built
# wherever the target system is Linux (native or cross); never for the bare-metal boards.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
    add_library(mpu6050_attitude_hal_linux STATIC i2c_dev.cpp kernel_io.cpp monotonic_clock.cpp)
    add_library(mpu6050_attitude::hal_linux ALIAS mpu6050_attitude_hal_linux)
    target_include_directories(mpu6050_attitude_hal_linux PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(mpu6050_attitude_hal_linux PUBLIC mpu6050_attitude::hal
                                                     PRIVATE mpu6050_attitude_warnings)
endif()
