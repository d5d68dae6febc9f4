# Host tests: one GoogleTest binary per layer (tests/<layer> mirrors the source tree).
find_package(GTest REQUIRED)
include(GoogleTest)

# project_add_gtest(NAME SOURCES file... [LIBS lib...])
# A GoogleTest binary with the project's warnings, the data paths from CMake (never a path
# climbing out of the source folder), and its tests registered one by one with ctest.
function(project_add_gtest name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main
                                          mpu6050_attitude_warnings)
    target_compile_definitions(${name} PRIVATE
        TEST_DATA_DIR="${TEST_DATA_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "unit;${name}")
endfunction()

foreach(layer fusion hal drivers host_sim firmware tooling docs)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
        add_subdirectory(${layer})
    endif()
endforeach()

if(BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
    add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/robustness/CMakeLists.txt)
    add_subdirectory(robustness)
endif()
# The viewer page in chromium and imu-sim view (plain host build only: tests/browser says why).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/browser/CMakeLists.txt)
    add_subdirectory(browser)
endif()

# The library used from another project (tests/consumer is that project, not part of this
# build): installed and found with find_package, through add_subdirectory and through
# FetchContent, on the host (run) and for the Cortex-M4F (built). In the plain Debug host build only: they configure and build
# their own trees, the same in every preset.
if(NOT SANITIZE AND NOT BUILD_BENCHMARKS AND NOT FUZZ)
    find_program(ARM_NONE_EABI_GXX arm-none-eabi-g++)
    foreach(consume package subdirectory fetchcontent)
        foreach(target host cortex_m4f)
            set(name consumer.${consume}.${target})
            set(toolchain "")
            if(target STREQUAL "cortex_m4f")
                if(NOT ARM_NONE_EABI_GXX)
                    continue()
                endif()
                set(toolchain ${PROJECT_SOURCE_DIR}/toolchain/cortex-m4f.cmake)
            endif()
            add_test(NAME ${name}
                     COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                             -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/${consume}_${target}
                             -DCONSUME=${consume} -DTOOLCHAIN=${toolchain}
                             -P ${PROJECT_SOURCE_DIR}/tests/consumer/run_consumer.cmake)
            set_tests_properties(${name} PROPERTIES LABELS "consumer" TIMEOUT 300
                                 SKIP_REGULAR_EXPRESSION "SKIPPED:")
        endforeach()
    endforeach()
    add_test(NAME consumer.version_from_git_tag
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/version
                     -P ${PROJECT_SOURCE_DIR}/tests/consumer/check_git_version.cmake)
    set_tests_properties(consumer.version_from_git_tag PROPERTIES LABELS "consumer")
endif()
