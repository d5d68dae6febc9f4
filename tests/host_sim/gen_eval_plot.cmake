# Command-level tests of gen -> replay -> eval -> plot, with the truth as an orientation CSV.
set(_g ${CMAKE_CURRENT_BINARY_DIR}/gen_static)
add_test(NAME imu_sim.gen.static_tilt
         COMMAND imu-sim gen --scenario static --roll 20 --pitch -10 --duration 10 --rest 2
                 --seed 3 --ideal -o ${_g}.csv --truth ${_g}_truth.csv)
set_tests_properties(imu_sim.gen.static_tilt PROPERTIES FIXTURES_SETUP gen_static
                     PASS_REGULAR_EXPRESSION "static, 2001 samples at 200 Hz")
add_test(NAME imu_sim.gen.replay
         COMMAND imu-sim replay ${_g}.csv --filter classic -o ${_g}_est.csv)
set_tests_properties(imu_sim.gen.replay PROPERTIES FIXTURES_REQUIRED gen_static
                     FIXTURES_SETUP gen_static_est)
# An ideal sensor at rest: classic starts from the first accelerometer sample, so the
# inclination error over the 8 s after the rest (the truth file's moving column) is only
# quantisation: 0.012 degrees RMSE, 0.017 at worst.
add_test(NAME imu_sim.eval.orientation_truth
         COMMAND imu-sim eval --truth ${_g}_truth.csv ${_g}_est.csv)
set_tests_properties(imu_sim.eval.orientation_truth PROPERTIES FIXTURES_REQUIRED gen_static_est
                     PASS_REGULAR_EXPRESSION "incl_rmse_deg=0\\.0[0-9]+\nincl_max_deg=0\\.0")
add_test(NAME imu_sim.plot.svg
         COMMAND imu-sim plot --truth ${_g}_truth.csv ${_g}_est.csv -o ${_g}.svg)
set_tests_properties(imu_sim.plot.svg PROPERTIES FIXTURES_REQUIRED gen_static_est
                     PASS_REGULAR_EXPRESSION "wrote .*gen_static.svg \\(2001 samples\\)")
add_test(NAME imu_sim.gen.unknown_scenario
         COMMAND imu-sim gen --scenario warp --duration 1 -o ${_g}_bad.csv)
set_tests_properties(imu_sim.gen.unknown_scenario PROPERTIES WILL_FAIL TRUE)
add_test(NAME imu_sim.plot.row_mismatch
         COMMAND imu-sim plot --truth ${TEST_DATA_DIR}/broad/broad_02_undisturbed_slow_rotation_B.csv.gz
                 ${_g}_est.csv -o ${_g}_bad.svg)
set_tests_properties(imu_sim.plot.row_mismatch PROPERTIES FIXTURES_REQUIRED gen_static_est
                     WILL_FAIL TRUE)

# The plot's panels: a turn about x at 90 deg/s for 10 s is 900 deg of roll, drawn unwrapped
# (tick labels up to 1000), not wrapped at +-180.
set(_r ${CMAKE_CURRENT_BINARY_DIR}/plot_rotate_x)
add_test(NAME imu_sim.plot.setup_rotate_x
         COMMAND ${CMAKE_COMMAND} -E env sh -c
                 "$<TARGET_FILE:imu-sim> gen --scenario rotate-x --rate-dps 90 --duration 12 --rest 2 --ideal -o ${_r}.csv --truth ${_r}_truth.csv && $<TARGET_FILE:imu-sim> replay ${_r}.csv -o ${_r}_est.csv")
set_tests_properties(imu_sim.plot.setup_rotate_x PROPERTIES FIXTURES_SETUP plot_rotate_x)
add_test(NAME imu_sim.plot.angles_unwrapped
         COMMAND ${CMAKE_COMMAND} -DIMU_SIM=$<TARGET_FILE:imu-sim> -DCASE=unwrapped -DBASE=${_r}
                 -P ${CMAKE_CURRENT_LIST_DIR}/plot_check.cmake)
# Without a truth (a board's capture): the estimate's angles only, no error panels; --quat
# draws four component panels; --from/--to keep the rows between.
add_test(NAME imu_sim.plot.without_truth_and_quaternion
         COMMAND ${CMAKE_COMMAND} -DIMU_SIM=$<TARGET_FILE:imu-sim> -DCASE=no_truth -DBASE=${_r}
                 -P ${CMAKE_CURRENT_LIST_DIR}/plot_check.cmake)
set_tests_properties(imu_sim.plot.angles_unwrapped imu_sim.plot.without_truth_and_quaternion
                     PROPERTIES FIXTURES_REQUIRED plot_rotate_x LABELS "cli;imu_sim")
# The RMSE in the inclination panel's title is eval's figure (BROAD trial 02, robust).
add_test(NAME imu_sim.plot.rmse_as_eval
         COMMAND ${CMAKE_COMMAND} -DIMU_SIM=$<TARGET_FILE:imu-sim> -DCASE=rmse
                 -DBASE=${CMAKE_CURRENT_BINARY_DIR}/plot_trial02
                 -DTRIAL=${TEST_DATA_DIR}/broad/broad_02_undisturbed_slow_rotation_B.csv.gz
                 -P ${CMAKE_CURRENT_LIST_DIR}/plot_check.cmake)
add_test(NAME imu_sim.plot.bad_window
         COMMAND imu-sim plot ${_g}_est.csv --from 5 --to 1 -o ${_g}_bad_window.svg)
set_tests_properties(imu_sim.plot.bad_window PROPERTIES FIXTURES_REQUIRED gen_static_est
                     PASS_REGULAR_EXPRESSION "--from must be before --to")
