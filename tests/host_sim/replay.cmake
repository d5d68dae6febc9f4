# Command-line tests of `imu-sim replay`.
set(_broad ${SHARED_DATA_DIR}/broad/broad_02_undisturbed_slow_rotation_B.csv.gz)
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
