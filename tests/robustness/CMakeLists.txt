# Robustness suite (docs/reliability.md): long replays through the application loop with
# seeded random faults. Label `robustness` (not `unit`: a run takes tens of seconds).
#   ctest --test-dir build/<dir> -L robustness
#   ROBUSTNESS_MINUTES=120 build/<dir>/tests/robustness/robustness_tests   (2 h per run)
add_executable(robustness_tests rig.cpp test_long_replay.cpp)
target_link_libraries(robustness_tests PRIVATE imu_sim_lib GTest::gtest GTest::gtest_main
                                               mpu6050_attitude_warnings)
if(SANITIZE)
    target_compile_definitions(robustness_tests PRIVATE ROBUSTNESS_SANITIZED)
endif()
gtest_discover_tests(robustness_tests DISCOVERY_TIMEOUT 120
                     PROPERTIES LABELS "robustness" TIMEOUT 900)

# Every imu-sim subcommand against hostile inputs and misuses (test_cli_hostile.cpp): run as a
# user would, under the sanitizers in the host-sanitize preset.
find_package(nlohmann_json 3 REQUIRED) # to check that eval --json is valid JSON
add_executable(cli_robustness_tests cli_runner.cpp test_cli_hostile.cpp)
target_link_libraries(cli_robustness_tests PRIVATE firmware_app nlohmann_json::nlohmann_json
                                                   GTest::gtest GTest::gtest_main
                                                   mpu6050_attitude_warnings)
target_include_directories(cli_robustness_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_robustness_tests PRIVATE IMU_SIM="$<TARGET_FILE:imu-sim>"
                                                        TEST_DATA_DIR="${TEST_DATA_DIR}"
                                                        PROJECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_robustness_tests imu-sim)
gtest_discover_tests(cli_robustness_tests DISCOVERY_TIMEOUT 120
                     PROPERTIES LABELS "robustness;cli" TIMEOUT 300)
