# Command-level tests of `imu-sim convert`: exit codes, exact output (stdout) and messages (stderr).
# This file does two jobs. Included from tests/host_sim/CMakeLists.txt, it registers the tests;
# run with `cmake -P` (CMAKE_SCRIPT_MODE_FILE set) it is the checker each test runs:
#   cmake -DIMU_SIM=... -DARGS=a|b|c [-DINPUT=file] [-DEXPECT_OUT_FILE=file] [-DEXPECT_OUT=regex]
#         [-DEXPECT_ERR=regex] -DEXPECT_RC=n -P convert.cmake
# ARGS uses '|' between arguments (CMake lists would split on ';' inside add_test).

if(CMAKE_SCRIPT_MODE_FILE)
    string(REPLACE "|" ";" args "${ARGS}")
    if(DEFINED INPUT)
        set(input INPUT_FILE "${INPUT}")
    else()
        set(input INPUT_FILE /dev/null)
    endif()
    execute_process(COMMAND "${IMU_SIM}" convert ${args} ${input}
                    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
    if(NOT "${rc}" STREQUAL "${EXPECT_RC}")
        message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_RC}\nstdout: ${out}\nstderr: ${err}")
    endif()
    if(DEFINED EXPECT_OUT_FILE)
        file(READ "${EXPECT_OUT_FILE}" expected)
        if(NOT out STREQUAL expected)
            message(FATAL_ERROR "stdout differs.\n--- got:\n${out}--- expected:\n${expected}")
        endif()
    endif()
    if(DEFINED EXPECT_OUT AND NOT out MATCHES "${EXPECT_OUT}")
        message(FATAL_ERROR "stdout does not match '${EXPECT_OUT}':\n${out}")
    endif()
    if(DEFINED EXPECT_ERR AND NOT err MATCHES "${EXPECT_ERR}")
        message(FATAL_ERROR "stderr does not match '${EXPECT_ERR}':\n${err}")
    endif()
    if(NOT DEFINED EXPECT_ERR AND NOT err STREQUAL "")
        message(FATAL_ERROR "unexpected stderr:\n${err}")
    endif()
    return()
endif()

set(convert_dir ${CMAKE_CURRENT_BINARY_DIR}/convert)
file(MAKE_DIRECTORY ${convert_dir})

# convert_case(NAME ARGS a|b|c RC n [INPUT text] [OUT text | OUT_REGEX regex] [ERR regex])
function(convert_case name)
    cmake_parse_arguments(C "" "ARGS;RC;INPUT;OUT;OUT_REGEX;ERR" "" ${ARGN})
    set(defs -DIMU_SIM=$<TARGET_FILE:imu-sim> "-DARGS=${C_ARGS}" -DEXPECT_RC=${C_RC})
    if(DEFINED C_INPUT)
        file(WRITE ${convert_dir}/${name}.in "${C_INPUT}")
        list(APPEND defs -DINPUT=${convert_dir}/${name}.in)
    endif()
    if(DEFINED C_OUT)
        file(WRITE ${convert_dir}/${name}.expected "${C_OUT}")
        list(APPEND defs -DEXPECT_OUT_FILE=${convert_dir}/${name}.expected)
    endif()
    if(DEFINED C_OUT_REGEX)
        list(APPEND defs "-DEXPECT_OUT=${C_OUT_REGEX}")
    endif()
    if(DEFINED C_ERR)
        list(APPEND defs "-DEXPECT_ERR=${C_ERR}")
    endif()
    add_test(NAME imu_sim.convert.${name}
             COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_LIST_DIR}/convert.cmake)
    set_tests_properties(imu_sim.convert.${name} PROPERTIES LABELS "cli;imu_sim")
endfunction()

# approx(VAR N): a regex for %.17g text of a value within about 1e-10 of the integer N.
function(approx var n)
    if(n EQUAL 0)
        set(${var} "(0|-?[0-9]\\.?[0-9]*e-1[0-9])" PARENT_SCOPE)
        return()
    endif()
    set(sign "")
    if(n LESS 0)
        set(sign "-")
        math(EXPR n "-(${n})")
    endif()
    math(EXPR below "${n} - 1")
    set(${var} "${sign}(${n}(\\.0000000000[0-9]*)?|${below}\\.9999999999[0-9]*)" PARENT_SCOPE)
endfunction()
foreach(v 0 10 20 30 -45 -10 90 180)
    approx(a${v} ${v})
endforeach()

# One rotation from the command line: yaw 90 deg (intrinsic ZYX) is 90 deg about z.
convert_case(euler_degrees_to_quat_from_arguments
    ARGS "--from|euler|--to|quat|--deg|--seq|ZYX|90|0|0" RC 0
    OUT "0.70710678118654757 0 0 0.70710678118654746\n")
# Column-vector convention, row major: 120 deg about (1,1,1) sends x to y, so column 0 is
# (0, 1, 0) and R(0,1) = 2(xy - wz) = 0, R(0,2) = 2(xz + wy) = 1 (the transpose would differ).
convert_case(quat_to_matrix_follows_the_column_vector_convention
    ARGS "--from|quat|--to|matrix|0.5|0.5|0.5|0.5" RC 0
    OUT "0 0 1 1 0 0 0 1 0\n")
# Extrinsic xyz (a, b, c) == intrinsic ZYX (c, b, a), as in SciPy; --to-seq changes the sequence.
convert_case(extrinsic_xyz_equals_intrinsic_zyx_reversed
    ARGS "--from|euler|--seq|xyz|--to|euler|--to-seq|ZYX|--deg|10|20|30" RC 0
    OUT_REGEX "^${a30} ${a20} ${a10}\n$")
# A batch on stdin: one line out per line in; blank and comment lines are copied through.
convert_case(batch_from_stdin_converts_each_line
    ARGS "--from|axis-angle|--to|rotvec|--deg" RC 0
    INPUT "0 0 2 90\n\n# half turn about x\n1,0,0,180\n0\t1\t0\t-45\n"
    OUT_REGEX "^0 0 ${a90}\n\n# half turn about x\n180 0 0\n0 ${a-45} 0\n$")
string(REPEAT "1 0 0 0\n" 1000 identity_lines)
string(REPEAT "1 0 0 0 1 0 0 0 1\n" 1000 identity_matrices)
convert_case(batch_of_a_thousand_lines
    ARGS "--from|quat|--to|matrix" RC 0 INPUT "${identity_lines}" OUT "${identity_matrices}")
# Malformed input: file:line, what was expected, non-zero exit; earlier lines are already written.
convert_case(short_line_names_stdin_line_and_expected_count
    ARGS "--from|quat|--to|euler" RC 1 INPUT "1 0 0 0\n\n1 2 3\n1 0 0 0\n"
    OUT "0 0 0\n\n"
    ERR "^<stdin>:3: expected 4 numbers for --from quat, got 3\n$")
convert_case(non_number_names_the_token
    ARGS "--from|rotvec|--to|quat" RC 1 INPUT "0.1 0.2 abc\n"
    OUT ""
    ERR "^<stdin>:1: expected 3 numbers for --from rotvec, got 'abc' which is not a finite number\n$")
convert_case(reflection_matrix_is_rejected
    ARGS "--from|matrix|--to|quat" RC 1 INPUT "1 0 0 0 1 0 0 0 -1\n" OUT ""
    ERR "^<stdin>:1: matrix is not a rotation")
convert_case(wrong_count_on_the_command_line
    ARGS "--from|matrix|--to|quat|1|0|0" RC 1 OUT ""
    ERR "^imu-sim convert: expected 9 numbers for --from matrix, got 3\n$")
convert_case(unknown_format_is_a_usage_error
    ARGS "--from|quaternion|--to|quat|1|0|0|0" RC 2 OUT ""
    ERR "--from quaternion: expected quat, matrix, euler, axis-angle or rotvec")
convert_case(unknown_sequence_is_a_usage_error
    ARGS "--from|euler|--seq|XYQ|--to|quat|1|2|3" RC 2 OUT "" ERR "sequence 'XYQ'")
# Gimbal lock is reported on stderr; the rotation is still printed with third angle 0, exit 0.
convert_case(gimbal_lock_is_reported_and_third_angle_zeroed
    ARGS "--from|euler|--to|euler|--seq|ZYX|--deg|30|90|40" RC 0
    OUT_REGEX "^${a-10} 90 0\n$" ERR "warning: gimbal lock")
convert_case(help_exits_zero
    ARGS "--help" RC 0 ERR "^$")

# The same malformed input straight through ctest's own exit-code check.
add_test(NAME imu_sim.convert.malformed_arguments_exit_non_zero
         COMMAND imu-sim convert --from quat --to matrix 1 2 x 4)
set_tests_properties(imu_sim.convert.malformed_arguments_exit_non_zero
                     PROPERTIES WILL_FAIL TRUE LABELS "cli;imu_sim")
