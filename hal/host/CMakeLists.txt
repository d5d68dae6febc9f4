# hal/host: the host implementations of the HAL interfaces (simulated clock, strict-replay,
# recorder and fault-injecting I2C buses). Builds under an operating system (the host, a Linux
# board), never for the bare-metal boards. The chip models live beside their
# drivers (drivers/mpu6050/sim).
if(NOT MPU6050_ATTITUDE_BARE_METAL AND MPU6050_ATTITUDE_BUILD_TOOLS)
    file(GLOB hal_host_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    add_library(hal_host STATIC ${hal_host_sources})
    target_include_directories(hal_host PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(hal_host PUBLIC mpu6050_attitude::hal PRIVATE mpu6050_attitude_warnings)
endif()
