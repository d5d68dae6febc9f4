# The viewer page (host_sim/viewer) in a real browser: Debian's chromium driven by node with
# playwright-core (from package-lock.json, installed by `npm ci` into this build folder by the
# browser.npm_ci fixture; no browser download), and `imu-sim view`. Plain host build only: the
# page and the server are the same in every preset. Without node or chromium installed the
# tests report SKIPPED (toolchain/setup.sh installs both); any other failure fails.
if(SANITIZE OR BUILD_BENCHMARKS OR FUZZ)
    return()
endif()
find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
set(browser_tests
    decoder_matches_imu_sim_decode decoder.test.cjs
    page_replays_capture page.test.cjs
    imu_sim_view_serves_and_streams view.test.cjs)
set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
configure_file(package.json ${npm_dir}/package.json COPYONLY)
configure_file(package-lock.json ${npm_dir}/package-lock.json COPYONLY)
if(NODE_EXECUTABLE AND NPM_EXECUTABLE)
    add_test(NAME browser.npm_ci
             COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --ignore-scripts
             WORKING_DIRECTORY ${npm_dir})
    set_tests_properties(browser.npm_ci PROPERTIES LABELS "browser" FIXTURES_SETUP browser_npm
                         TIMEOUT 300)
endif()
while(browser_tests)
    list(POP_FRONT browser_tests name script)
    if(NODE_EXECUTABLE AND NPM_EXECUTABLE)
        add_test(NAME browser.${name}
                 COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script})
        set_tests_properties(browser.${name} PROPERTIES
            FIXTURES_REQUIRED browser_npm
            ENVIRONMENT "IMU_SIM=$<TARGET_FILE:imu-sim>;WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name};VIEWER_DIR=${PROJECT_SOURCE_DIR}/host_sim/viewer;TEST_DATA_DIR=${TEST_DATA_DIR};NODE_MODULES_DIR=${npm_dir}/node_modules")
    else()
        add_test(NAME browser.${name}
                 COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: node and npm are not installed (toolchain/setup.sh installs them)")
    endif()
    set_tests_properties(browser.${name} PROPERTIES LABELS "browser" TIMEOUT 300
                         SKIP_REGULAR_EXPRESSION "SKIPPED:")
endwhile()
