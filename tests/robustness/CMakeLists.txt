# Robustness suite (docs/reliability.md): long replays through the application loop with
# seeded random faults. Label `robustness` (not `unit`: a run takes tens of seconds).
#   ctest --test-dir build/<dir> -L robustness
#   ROBUSTNESS_MINUTES=120 build/<dir>/tests/robustness/robustness_tests   (2 h per run)
add_executable(robustness_tests rig.cpp test_long_replay.cpp)
target_link_libraries(robustness_tests PRIVATE imu_sim_lib GTest::gtest GTest::gtest_main
                                               project_warnings)
if(SANITIZE)
    target_compile_definitions(robustness_tests PRIVATE ROBUSTNESS_SANITIZED)
endif()
gtest_discover_tests(robustness_tests DISCOVERY_TIMEOUT 120
                     PROPERTIES LABELS "robustness" TIMEOUT 900)
