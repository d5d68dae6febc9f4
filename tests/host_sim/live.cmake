# imu-sim decode and send live, against a board on a pseudo-terminal (tests/host_sim/
# live_check.py): rows within 100 ms of their bytes, commands before decoding, send's replies,
# Ctrl-C, the terminal status line.
find_program(LIVE_PYTHON3 python3)
if(LIVE_PYTHON3)
    foreach(case latency commands send interrupt status_line)
        add_test(NAME imu_sim.live.${case}
                 COMMAND ${LIVE_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/live_check.py
                         $<TARGET_FILE:imu-sim> ${TEST_DATA_DIR}/protocol
                         ${CMAKE_CURRENT_BINARY_DIR}/live/${case} ${case})
        set_tests_properties(imu_sim.live.${case} PROPERTIES LABELS "cli;imu_sim;live"
                             TIMEOUT 120)
    endforeach()
endif()

# Command-line tests of `imu-sim live` that need no I2C bus (the runs over the register model are
# in test_live.cpp).
add_test(NAME imu_sim.live.help COMMAND imu-sim live --help)
set_tests_properties(imu_sim.live.help PROPERTIES PASS_REGULAR_EXPRESSION "--record")
# A bus that does not exist: the path and the operating system's reason, exit status 1, and no
# output file left behind.
add_test(NAME imu_sim.live.nonexistent_bus
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:imu-sim>;live;--i2c;/dev/i2c-99;-o;live_never.csv"
                 -DEXPECT_EXIT=1
                 "-DEXPECT_REGEX=imu-sim live: /dev/i2c-99: cannot open: No such file or directory"
                 -P ${PROJECT_SOURCE_DIR}/toolchain/run_expect.cmake)
add_test(NAME imu_sim.live.not_an_adapter
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:imu-sim>;live;--i2c;/dev/null;-o;live_never.csv"
                 -DEXPECT_EXIT=1 "-DEXPECT_REGEX=/dev/null: I2C_FUNCS failed: "
                 -P ${PROJECT_SOURCE_DIR}/toolchain/run_expect.cmake)
add_test(NAME imu_sim.live.bad_address
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:imu-sim>;live;--i2c;/dev/i2c-1;-o;x.csv;--address;0x70"
                 -DEXPECT_EXIT=2 "-DEXPECT_REGEX=--address: expected 0x68 or 0x69"
                 -P ${PROJECT_SOURCE_DIR}/toolchain/run_expect.cmake)
