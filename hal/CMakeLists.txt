# hal: interfaces (I2C bus, UART byte sink, clock, Result) and their implementations per target.
add_library(mpu6050_attitude_hal INTERFACE)
add_library(mpu6050_attitude::hal ALIAS mpu6050_attitude_hal)
set_target_properties(mpu6050_attitude_hal PROPERTIES EXPORT_NAME hal)
target_include_directories(mpu6050_attitude_hal INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/mpu6050_attitude>)
target_compile_features(mpu6050_attitude_hal INTERFACE cxx_std_17)
# The default programming-error handler (weak: a program's own hal_assert_failed replaces it).
add_library(mpu6050_attitude_hal_assert STATIC assert.cpp)
add_library(mpu6050_attitude::hal_assert ALIAS mpu6050_attitude_hal_assert)
set_target_properties(mpu6050_attitude_hal_assert PROPERTIES EXPORT_NAME hal_assert)
target_include_directories(mpu6050_attitude_hal_assert PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/mpu6050_attitude>)
target_compile_features(mpu6050_attitude_hal_assert PUBLIC cxx_std_17)
target_link_libraries(mpu6050_attitude_hal_assert
                      PRIVATE $<BUILD_INTERFACE:mpu6050_attitude_warnings>)
target_link_libraries(mpu6050_attitude_hal INTERFACE mpu6050_attitude_hal_assert)

# Each implementation folder decides for itself whether it builds for the current target.
foreach(impl host linux cortex_m stm32 stm32f4 stm32f1 semihosting)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${impl}/CMakeLists.txt)
        add_subdirectory(${impl})
    endif()
endforeach()
