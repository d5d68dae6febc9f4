# The freestanding trace model (hal/trace/): line grammar and messages, record text, the stream
# replay bus of the emulated boards over a string, checked against the host parser.
file(GLOB trace_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
project_add_gtest(trace_tests SOURCES ${trace_test_sources} LIBS imu_sim_lib mpu6050_attitude::hal)
