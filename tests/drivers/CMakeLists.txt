# MPU-6050 driver tests over scripted, replay and register-model buses, and the tests of the
# register model itself (sim/, beside drivers/mpu6050/sim).
file(GLOB driver_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
                                                ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
if(driver_test_sources)
    project_add_gtest(driver_tests SOURCES ${driver_test_sources}
                      LIBS imu_sim_lib mpu6050_attitude::driver mpu6050_sim)
endif()
