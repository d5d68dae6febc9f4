# Host tests of the firmware's portable parts (output protocol, command parser, formatting).
file(GLOB firmware_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(firmware_test_sources)
    project_add_gtest(firmware_tests SOURCES ${firmware_test_sources} LIBS imu_sim_lib)
endif()
