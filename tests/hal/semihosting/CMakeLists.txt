# The emulated boards' freestanding trace-line parser, checked against the host parser.
project_add_gtest(semihosting_trace_tests SOURCES test_trace_line.cpp LIBS imu_sim_lib hal)
