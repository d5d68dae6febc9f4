# Command-level tests of `imu-sim check` (included by tests/host_sim/CMakeLists.txt).
set(_traces ${TEST_DATA_DIR}/traces)
add_test(NAME imu_sim.check.help COMMAND imu-sim check --help)
set_tests_properties(imu_sim.check.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: imu-sim check TRACE")
add_test(NAME imu_sim.check.valid_trace_summary COMMAND imu-sim check ${_traces}/bringup_default.trace)
set_tests_properties(imu_sim.check.valid_trace_summary PROPERTIES PASS_REGULAR_EXPRESSION
    "transactions: 26.*0x68  w 10  wr 16  r 0  errors 0.*errors recorded: none.*samples: 4 sample-block reads")
add_test(NAME imu_sim.check.recorded_nack_counted COMMAND imu-sim check ${_traces}/bringup_probe_nack.trace)
set_tests_properties(imu_sim.check.recorded_nack_counted PROPERTIES PASS_REGULAR_EXPRESSION
    "errors recorded: addr_nack 1")
add_test(NAME imu_sim.check.malformed_trace_fails COMMAND imu-sim check ${_traces}/malformed_bad_hex.trace)
set_tests_properties(imu_sim.check.malformed_trace_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME imu_sim.check.malformed_trace_names_line COMMAND imu-sim check ${_traces}/malformed_bad_hex.trace)
set_tests_properties(imu_sim.check.malformed_trace_names_line PROPERTIES PASS_REGULAR_EXPRESSION
    "malformed_bad_hex.trace:4: expected bytes written as hex digits, found '6BZ0'")
add_test(NAME imu_sim.check.missing_file_fails COMMAND imu-sim check ${_traces}/does_not_exist.trace)
set_tests_properties(imu_sim.check.missing_file_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME imu_sim.check.no_argument_fails COMMAND imu-sim check)
set_tests_properties(imu_sim.check.no_argument_fails PROPERTIES WILL_FAIL TRUE)
