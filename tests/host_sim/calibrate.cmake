# Command-line tests of `imu-sim calibrate` and `imu-sim replay --calibration`.
set(_cal_dir ${CMAKE_CURRENT_BINARY_DIR}/calibrate)
file(MAKE_DIRECTORY ${_cal_dir})
add_test(NAME imu_sim.calibrate.help COMMAND imu-sim calibrate --help)
set_tests_properties(imu_sim.calibrate.help PROPERTIES PASS_REGULAR_EXPRESSION "--method")

# A six-position capture as a sample CSV and as a register trace: the same calibration.
add_test(NAME imu_sim.calibrate.gen_six_position
         COMMAND imu-sim gen --scenario six-position --duration 95 --sensor-seed 42
                 -o ${_cal_dir}/six.csv)
add_test(NAME imu_sim.calibrate.gen_six_position_trace
         COMMAND imu-sim gen --scenario six-position --duration 95 --sensor-seed 42
                 -o ${_cal_dir}/six.trace)
set_tests_properties(imu_sim.calibrate.gen_six_position PROPERTIES FIXTURES_SETUP cal_six)
set_tests_properties(imu_sim.calibrate.gen_six_position_trace PROPERTIES FIXTURES_SETUP cal_six)
add_test(NAME imu_sim.calibrate.six_position
         COMMAND imu-sim calibrate ${_cal_dir}/six.csv -o ${_cal_dir}/cal.json)
set_tests_properties(imu_sim.calibrate.six_position PROPERTIES FIXTURES_REQUIRED cal_six
    FIXTURES_SETUP cal_json
    PASS_REGULAR_EXPRESSION "18 still poses.*accel offset g      -0.0118. -0.0368. -0.0161")
add_test(NAME imu_sim.calibrate.six_position_trace
         COMMAND imu-sim calibrate ${_cal_dir}/six.trace --method fit)
set_tests_properties(imu_sim.calibrate.six_position_trace PROPERTIES FIXTURES_REQUIRED cal_six
    PASS_REGULAR_EXPRESSION "18 still poses.*method fit.*accel offset g      -0.0117. -0.0367. -0.0162")

# Faces missing: exit 1, and the report says which.
add_test(NAME imu_sim.calibrate.gen_short
         COMMAND imu-sim gen --scenario six-position --duration 20 -o ${_cal_dir}/short.csv)
set_tests_properties(imu_sim.calibrate.gen_short PROPERTIES FIXTURES_SETUP cal_short)
add_test(NAME imu_sim.calibrate.missing_poses
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:imu-sim>;calibrate;${_cal_dir}/short.csv"
                 -DEXPECT_EXIT=1 "-DEXPECT_REGEX=short.csv: missing poses: -x up -y up -z up"
                 -P ${PROJECT_SOURCE_DIR}/toolchain/run_expect.cmake)
set_tests_properties(imu_sim.calibrate.missing_poses PROPERTIES FIXTURES_REQUIRED cal_short)

# No still pose at all.
add_test(NAME imu_sim.calibrate.gen_rotating
         COMMAND imu-sim gen --scenario rotate-x --rest 0 --duration 5 -o ${_cal_dir}/spin.csv)
set_tests_properties(imu_sim.calibrate.gen_rotating PROPERTIES FIXTURES_SETUP cal_spin)
add_test(NAME imu_sim.calibrate.no_still_pose
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:imu-sim>;calibrate;${_cal_dir}/spin.csv"
                 -DEXPECT_EXIT=1 "-DEXPECT_REGEX=spin.csv: no still pose found"
                 -P ${PROJECT_SOURCE_DIR}/toolchain/run_expect.cmake)
set_tests_properties(imu_sim.calibrate.no_still_pose PROPERTIES FIXTURES_REQUIRED cal_spin)

# replay --calibration: applied in the application's sample path; a malformed file is an error
# naming the file and line.
add_test(NAME imu_sim.replay.with_calibration
         COMMAND imu-sim replay ${_cal_dir}/six.csv --calibration ${_cal_dir}/cal.json
                 -o ${_cal_dir}/six_estimate.csv)
set_tests_properties(imu_sim.replay.with_calibration PROPERTIES
    FIXTURES_REQUIRED "cal_six;cal_json" PASS_REGULAR_EXPRESSION "19001 estimates")
file(WRITE ${_cal_dir}/bad.json "{\n  \"format\": \"imu-sim calibration\",\n  \"accel_offset_g\": [0, 0]\n}\n")
add_test(NAME imu_sim.replay.malformed_calibration
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:imu-sim>;replay;${_cal_dir}/six.csv;--calibration;${_cal_dir}/bad.json;-o;${_cal_dir}/bad_estimate.csv"
                 -DEXPECT_EXIT=1
                 "-DEXPECT_REGEX=bad.json:3: \"accel_offset_g\": expected an array of 3 finite numbers"
                 -P ${PROJECT_SOURCE_DIR}/toolchain/run_expect.cmake)
set_tests_properties(imu_sim.replay.malformed_calibration PROPERTIES FIXTURES_REQUIRED cal_six)

# End to end: calibrate, then the smooth walkthrough seeds 1-10 with the same sensor: on
# average within 0.2 degrees of the ideal sensor's inclination RMSE.
add_test(NAME imu_sim.calibrate.e2e_smooth_inclination
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_e2e.sh $<TARGET_FILE:imu-sim>
                 ${_cal_dir}/e2e 0.2)
set_tests_properties(imu_sim.calibrate.e2e_smooth_inclination PROPERTIES TIMEOUT 300)
# The same with what the board computes itself (`cal six` and `cal`: per-axis accelerometer
# offset and scale, gyro bias, no gyro gain): better than raw, and within 0.75 degrees of the
# ideal runs (measured 1.029 against 0.353; the simulated gyro's scale errors of up to 2 % are
# what is left, docs/calibration.md).
add_test(NAME imu_sim.calibrate.e2e_smooth_inclination_board
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_e2e.sh $<TARGET_FILE:imu-sim>
                 ${_cal_dir}/e2e_board 0.75 board)
set_tests_properties(imu_sim.calibrate.e2e_smooth_inclination_board PROPERTIES TIMEOUT 300)

# The board commands of a calibration: 24 lines, the record's order.
add_test(NAME imu_sim.calibrate.board_commands
         COMMAND imu-sim calibrate ${_cal_dir}/six.csv --method board
                 --commands ${_cal_dir}/cal.cmds)
set_tests_properties(imu_sim.calibrate.board_commands PROPERTIES FIXTURES_REQUIRED cal_six
    FIXTURES_SETUP cal_cmds
    PASS_REGULAR_EXPRESSION "method board.*accel cross-axis    xy \\+0.00000")
add_test(NAME imu_sim.calibrate.board_commands_file
         COMMAND ${CMAKE_COMMAND} -E cat ${_cal_dir}/cal.cmds)
set_tests_properties(imu_sim.calibrate.board_commands_file PROPERTIES FIXTURES_REQUIRED cal_cmds
    PASS_REGULAR_EXPRESSION "^cal ao0 -19[5-9][0-9][0-9][0-9]\ncal ao1 -6[0-9]+\n(cal [ag][og][0-2]+ -?[0-9]+\n)+cal gg22 16777216\n$")
