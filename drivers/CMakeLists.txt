# drivers: sensor drivers, templates over the hal bus and clock types.
add_library(mpu6050_attitude_driver INTERFACE)
add_library(mpu6050_attitude::driver ALIAS mpu6050_attitude_driver)
set_target_properties(mpu6050_attitude_driver PROPERTIES EXPORT_NAME driver)
target_include_directories(mpu6050_attitude_driver INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/mpu6050_attitude>)
# fusion: the maths types of the samples
target_link_libraries(mpu6050_attitude_driver INTERFACE mpu6050_attitude::hal
                                                        mpu6050_attitude::fusion)

# drivers/mpu6050/sim: the MPU-6050 register model, the chip's emulator beside its driver, for the
# host tests and tools (it uses the heap and doubles: never linked into firmware).
if(NOT MPU6050_ATTITUDE_BARE_METAL AND MPU6050_ATTITUDE_BUILD_TOOLS)
    file(GLOB mpu6050_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpu6050/sim/*.cpp)
    add_library(mpu6050_sim STATIC ${mpu6050_sim_sources})
    target_link_libraries(mpu6050_sim PUBLIC mpu6050_attitude::driver hal_host
                                      PRIVATE mpu6050_attitude_warnings)
endif()
