# Command-level tests of `imu-sim decode`: exit codes, the estimate CSV it writes, the counters it
# prints, and (with python3) the serial path over a pseudo-terminal.
# This file does two jobs. Included from tests/host_sim/CMakeLists.txt, it registers the tests;
# run with `cmake -P` (CMAKE_SCRIPT_MODE_FILE set) it is the checker each test runs:
#   cmake -DIMU_SIM=... -DARGS=a|b|c -DEXPECT_RC=n [-DOUT_FILE=f] [-DEXPECT_FILE=f]
#         [-DEXPECT_ROWS=n] [-DEXPECT_OUT=regex] [-DEXPECT_ERR=regex] -P decode.cmake
# ARGS uses '|' between arguments (CMake lists would split on ';' inside add_test).

if(CMAKE_SCRIPT_MODE_FILE)
    string(REPLACE "|" ";" args "${ARGS}")
    if(DEFINED OUT_FILE)
        file(REMOVE "${OUT_FILE}")
    endif()
    execute_process(COMMAND "${IMU_SIM}" decode ${args}
                    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
    if(NOT "${rc}" STREQUAL "${EXPECT_RC}")
        message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_RC}\nstdout: ${out}\nstderr: ${err}")
    endif()
    if(DEFINED EXPECT_FILE)
        file(READ "${EXPECT_FILE}" expected)
        if(DEFINED OUT_FILE)
            file(READ "${OUT_FILE}" got)
        else()
            set(got "${out}")
        endif()
        if(NOT got STREQUAL expected)
            message(FATAL_ERROR "output differs.\n--- got:\n${got}--- expected:\n${expected}")
        endif()
    endif()
    if(DEFINED EXPECT_ROWS)
        file(STRINGS "${OUT_FILE}" lines)
        list(LENGTH lines n)
        math(EXPR rows "${n} - 1")
        if(NOT rows EQUAL EXPECT_ROWS)
            message(FATAL_ERROR "${rows} rows in ${OUT_FILE}, expected ${EXPECT_ROWS}")
        endif()
    endif()
    if(DEFINED EXPECT_OUT AND NOT out MATCHES "${EXPECT_OUT}")
        message(FATAL_ERROR "stdout does not match '${EXPECT_OUT}':\n${out}")
    endif()
    if(DEFINED EXPECT_ERR AND NOT err MATCHES "${EXPECT_ERR}")
        message(FATAL_ERROR "stderr does not match '${EXPECT_ERR}':\n${err}")
    endif()
    return()
endif()

set(decode_checker ${CMAKE_CURRENT_LIST_FILE})
set(decode_dir ${CMAKE_CURRENT_BINARY_DIR}/decode)
set(decode_data ${TEST_DATA_DIR}/protocol)
file(MAKE_DIRECTORY ${decode_dir})

# decode_case(NAME ARGS a|b|c RC n [OUT file] [EXPECT file] [ROWS n] [STDOUT regex] [STDERR regex])
function(decode_case name)
    cmake_parse_arguments(C "" "ARGS;RC;OUT;EXPECT;ROWS;STDOUT;STDERR" "" ${ARGN})
    set(defs -DIMU_SIM=$<TARGET_FILE:imu-sim> "-DARGS=${C_ARGS}" -DEXPECT_RC=${C_RC})
    foreach(pair "OUT;OUT_FILE" "EXPECT;EXPECT_FILE" "ROWS;EXPECT_ROWS" "STDOUT;EXPECT_OUT"
                 "STDERR;EXPECT_ERR")
        list(GET pair 0 key)
        list(GET pair 1 def)
        if(DEFINED C_${key})
            list(APPEND defs "-D${def}=${C_${key}}")
        endif()
    endforeach()
    add_test(NAME imu_sim.decode.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${decode_checker})
    set_tests_properties(imu_sim.decode.${name} PROPERTIES LABELS "cli;imu_sim")
endfunction()

set(counts_binary "frames: +8\ncrc errors: +1\nmalformed: +1\ngarbage bytes: +41\nsequence gaps: +2 \\(2 frames lost\\)\nsequence restarts: +0\ntime jumps: +0\ninvalid samples: +0\nmessages: +1\n")
decode_case(binary_golden_stream
    ARGS "${decode_data}/stream_binary.bin|-o|${decode_dir}/binary.csv" RC 0
    OUT ${decode_dir}/binary.csv EXPECT ${decode_data}/stream_binary_expected.csv
    STDOUT "${counts_binary}" STDERR "device: cal done")
decode_case(text_golden_stream
    ARGS "${decode_data}/stream_text.txt|--mode|text|-o|${decode_dir}/text.csv" RC 0
    OUT ${decode_dir}/text.csv EXPECT ${decode_data}/stream_text_expected.csv
    STDOUT "frames: +8\ncrc errors: +0\nmalformed: +1\ngarbage bytes: +79\nsequence gaps: +2 \\(2 frames lost\\)")
# Without --mode the stream tells its mode: the text capture decodes as with --mode text.
decode_case(text_mode_told_from_the_stream
    ARGS "${decode_data}/stream_text.txt|-o|${decode_dir}/text_auto.csv" RC 0
    OUT ${decode_dir}/text_auto.csv EXPECT ${decode_data}/stream_text_expected.csv
    STDOUT "\\(text\\)\nframes: +8\ncrc errors: +0\nmalformed: +1")
decode_case(binary_mode_told_from_the_stream
    ARGS "${decode_data}/stream_binary.bin|-o|${decode_dir}/binary_auto.csv" RC 0
    OUT ${decode_dir}/binary_auto.csv EXPECT ${decode_data}/stream_binary_expected.csv
    STDOUT "\\(binary\\)\n${counts_binary}")
# Serial-plotter lines: sample 0 is the identity, sample 1 a 10 degree turn about z (yaw).
decode_case(plotter_format
    ARGS "${decode_data}/stream_binary.bin|--format|plotter|--count|2|-o|${decode_dir}/plot.txt"
    RC 0 EXPECT ${decode_data}/stream_binary_plotter.txt OUT ${decode_dir}/plot.txt)
decode_case(commands_need_a_serial_port
    ARGS "${decode_data}/stream_binary.bin|--command|status|-o|${decode_dir}/cmd.csv" RC 1
    STDERR "stream_binary.bin: commands can only be sent to a serial port")
decode_case(csv_to_stdout_and_counters_to_stderr
    ARGS "--mode=binary|${decode_data}/stream_binary.bin|-o|-" RC 0
    EXPECT ${decode_data}/stream_binary_expected.csv STDERR "${counts_binary}")
decode_case(stops_after_count
    ARGS "${decode_data}/stream_binary.bin|--count|3|-o|${decode_dir}/count.csv" RC 0
    OUT ${decode_dir}/count.csv ROWS 3 STDOUT "stopped: +--count reached")
decode_case(help ARGS "--help" RC 0 STDOUT "usage: imu-sim decode INPUT.*--baud")
decode_case(missing_input
    ARGS "${decode_dir}/no_such_file.bin|-o|${decode_dir}/x.csv" RC 1
    STDERR "no_such_file.bin: cannot open")
decode_case(wrong_mode_finds_no_frames
    ARGS "${decode_data}/stream_binary.bin|--mode|text|-o|${decode_dir}/wrong.csv" RC 1
    STDERR "no valid text samples found \\(wrong --mode\\?\\)")
decode_case(bad_mode ARGS "x.bin|--mode|hex|-o|y.csv" RC 2
    STDERR "--mode: expected one of auto, binary, text, got 'hex'")
decode_case(bad_baud ARGS "/dev/ttyUSB0|--baud|12345|-o|y.csv" RC 2
    STDERR "--baud: expected a standard rate")
decode_case(bad_count ARGS "x.bin|--count|0|-o|y.csv" RC 2
    STDERR "--count: expected a whole number in \\[1, ")
decode_case(missing_output ARGS "x.bin" RC 2 STDERR "missing -o")
decode_case(unknown_option ARGS "x.bin|--bogus|-o|y.csv" RC 2 STDERR "unknown option '--bogus'")

# The serial path end to end: a pseudo-terminal stands in for /dev/ttyUSB0; Python writes the
# golden stream into the master while imu-sim decode reads the slave (raw mode, baud set).
find_program(DECODE_PYTHON3 python3)
if(DECODE_PYTHON3)
    file(WRITE ${decode_dir}/pty_check.py [=[
import os, subprocess, sys, time, tty
imu_sim, stream, expected, out = sys.argv[1:5]
master, slave = os.openpty()
tty.setraw(slave)  # raw before any byte arrives; kept open so no write is lost
cmd = [imu_sim, 'decode', os.ttyname(slave), '--baud', '230400', '--count', '8',
       '--seconds', '20', '-o', out]
p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
time.sleep(0.3)
data = open(stream, 'rb').read()
for i in range(0, len(data), 17):  # in small bursts, as a UART delivers it
    os.write(master, data[i:i + 17])
    time.sleep(0.002)
stdout, stderr = p.communicate(timeout=30)
stdout, stderr = stdout.decode(), stderr.decode()
problems = []
if p.returncode != 0:
    problems.append('exit code %d' % p.returncode)
for want in ('serial 230400 baud', 'frames:            8', 'crc errors:        1',
             'sequence gaps:     2 (2 frames lost)', 'stopped:           --count reached'):
    if want not in stdout:
        problems.append('missing "%s"' % want)
if open(out).read() != open(expected).read():
    problems.append('estimate CSV differs from ' + expected)
if problems:
    sys.exit('\n'.join(problems) + '\nstdout:\n' + stdout + '\nstderr:\n' + stderr)
]=])
    add_test(NAME imu_sim.decode.serial_pty_end_to_end
             COMMAND ${DECODE_PYTHON3} ${decode_dir}/pty_check.py $<TARGET_FILE:imu-sim>
                     ${decode_data}/stream_binary.bin ${decode_data}/stream_binary_expected.csv
                     ${decode_dir}/pty.csv)
    set_tests_properties(imu_sim.decode.serial_pty_end_to_end PROPERTIES LABELS "cli;imu_sim"
                         TIMEOUT 60)
endif()
