# firmware: the only place that wires parts together: boards (startup, vectors, linker scripts,
# clocks, pins), the application loop and the output protocol.

# The output protocol (binary frames, text lines, CRC, COBS): header-only, freestanding; the
# boards, the host decoder and other programs that read or write the board's stream use it.
add_library(mpu6050_attitude_protocol INTERFACE)
add_library(mpu6050_attitude::protocol ALIAS mpu6050_attitude_protocol)
set_target_properties(mpu6050_attitude_protocol PROPERTIES EXPORT_NAME protocol)
target_include_directories(mpu6050_attitude_protocol INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/mpu6050_attitude>)
target_link_libraries(mpu6050_attitude_protocol INTERFACE mpu6050_attitude::fusion
                                                          mpu6050_attitude::hal)

# The application loop: header-only, linked by the boards and by the host replay alike.
add_library(firmware_app INTERFACE)
target_include_directories(firmware_app INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(firmware_app INTERFACE mpu6050_attitude::protocol mpu6050_attitude::driver)

if(MPU6050_ATTITUDE_BARE_METAL AND MPU6050_ATTITUDE_BUILD_FIRMWARE)
    add_subdirectory(boards)
endif()
