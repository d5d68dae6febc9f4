# hal/linux over the seam: the i2c-dev bus (message splitting, errno -> I2cError, recovery) and
# the driver on it against the MPU-6050 register model; the monotonic clock; opening a device.
if(TARGET mpu6050_attitude_hal_linux)
    file(GLOB hal_linux_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    project_add_gtest(hal_linux_tests SOURCES ${hal_linux_test_sources}
                      LIBS mpu6050_attitude::hal_linux mpu6050_sim)
endif()
