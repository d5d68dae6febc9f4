# HAL tests: host buses (replay, recorder, fault injection; over the register model of
# drivers/mpu6050/sim).
file(GLOB hal_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(hal_test_sources)
    project_add_gtest(hal_tests SOURCES ${hal_test_sources} LIBS imu_sim_lib mpu6050_attitude::hal)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stm32/CMakeLists.txt)
    add_subdirectory(stm32)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/trace/CMakeLists.txt)
    add_subdirectory(trace)
endif()
