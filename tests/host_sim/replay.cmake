# Command-line tests of `imu-sim replay`.
set(_broad ${TEST_DATA_DIR}/broad/broad_02_undisturbed_slow_rotation_B.csv.gz)
add_test(NAME imu_sim.replay.help COMMAND imu-sim replay --help)
set_tests_properties(imu_sim.replay.help PROPERTIES PASS_REGULAR_EXPRESSION "--filter")
add_test(NAME imu_sim.replay.unknown_filter COMMAND imu-sim replay ${_broad} --filter nope -o x.csv)
set_tests_properties(imu_sim.replay.unknown_filter PROPERTIES WILL_FAIL TRUE)
add_test(NAME imu_sim.replay.missing_file COMMAND imu-sim replay /nonexistent.csv.gz -o x.csv)
set_tests_properties(imu_sim.replay.missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME imu_sim.replay.broad02_classic
         COMMAND imu-sim replay ${_broad} --filter classic --beta 0.033
                 -o ${CMAKE_CURRENT_BINARY_DIR}/replay_broad02_classic.csv)
set_tests_properties(imu_sim.replay.broad02_classic PROPERTIES
    FIXTURES_SETUP replay_broad02 PASS_REGULAR_EXPRESSION "53240 estimates")

# A bus that stays stuck after a failed recovery: the driver gives up, and the replay must stop
# with the line of the first record it could not replay (not wait for the rest for ever), on the
# host and in the emulated image (board::ExitStatus::ReplayDriverGaveUp,
# firmware/boards/exit_status.hpp).
set(_stuck ${TEST_DATA_DIR}/traces/stuck_after_recovery.trace)
add_test(NAME imu_sim.replay.stuck_bus_fails COMMAND imu-sim replay ${_stuck} -o stuck.csv)
set_tests_properties(imu_sim.replay.stuck_bus_fails PROPERTIES WILL_FAIL TRUE TIMEOUT 30)
add_test(NAME imu_sim.replay.stuck_bus_names_line COMMAND imu-sim replay ${_stuck} -o stuck.csv)
set_tests_properties(imu_sim.replay.stuck_bus_names_line PROPERTIES TIMEOUT 30
    PASS_REGULAR_EXPRESSION "stuck_after_recovery.trace:48: the driver gave up .*2 records not replayed")
set(_stuck_elf ${PROJECT_SOURCE_DIR}/build/qemu-netduinoplus2/firmware/boards/replay-fw.elf)
add_test(NAME imu_sim.qemu.stuck_bus_names_reason
         COMMAND ${CMAKE_COMMAND} "-DREQUIRES=${_stuck_elf}" -DREQUIRES_PROGRAMS=qemu-system-arm
                 "-DCMD=$<TARGET_FILE:imu-sim>;qemu;--board;netduinoplus2;--elf;${_stuck_elf};--timeout;60;${_stuck};-o;stuck_qemu.csv"
                 -DEXPECT_EXIT=1
                 "-DEXPECT_REGEX=status 13 \\(the driver gave up: bus stuck after a failed recovery\\)"
                 -P ${PROJECT_SOURCE_DIR}/toolchain/run_expect.cmake)
set_tests_properties(imu_sim.qemu.stuck_bus_names_reason PROPERTIES TIMEOUT 90 LABELS qemu
                     SKIP_REGULAR_EXPRESSION "SKIPPED:")

# A gain beyond the float range is an error, not an undefined conversion.
add_test(NAME imu_sim.replay.beta_out_of_float_range
         COMMAND imu-sim replay ${_broad} --filter classic --beta 1e300 -o beta.csv)
set_tests_properties(imu_sim.replay.beta_out_of_float_range PROPERTIES
    PASS_REGULAR_EXPRESSION "--beta 1e\\+300: out of the float range")

# --bias: the filter's gyro bias estimate per row, in the columns of `gen --truth`'s true bias
# (the static recording of gen_eval_plot.cmake); the application's output has none.
add_test(NAME imu_sim.replay.direct_bias_columns
         COMMAND imu-sim replay ${CMAKE_CURRENT_BINARY_DIR}/gen_static.csv --direct --bias -o -)
set_tests_properties(imu_sim.replay.direct_bias_columns PROPERTIES FIXTURES_REQUIRED gen_static
    PASS_REGULAR_EXPRESSION "t_s,qw,qx,qy,qz,gyro_bias_x_rad_s,gyro_bias_y_rad_s,gyro_bias_z_rad_s\n[0-9.]+,[^,]+,[^,]+,[^,]+,[^,]+,[^,]+,[^,]+,[^,\n]+\n")
add_test(NAME imu_sim.replay.bias_needs_direct COMMAND imu-sim replay ${_broad} --bias -o bias.csv)
set_tests_properties(imu_sim.replay.bias_needs_direct PROPERTIES
    PASS_REGULAR_EXPRESSION "--bias needs --direct")
