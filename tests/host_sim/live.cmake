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
