# cmake -DQEMU=qemu-system-arm -DMACHINE=netduinoplus2 -DELF=fw.elf -DEXPECT_EXIT=0
#       "-DEXPECT_REGEX=re1@@re2" [-DTIMEOUT=60] [-DWORKDIR=dir] [-DEXTRA_ARGS=...] -P run_qemu.cmake
# Boots the image under QEMU (first UART on stdout, semihosting on, so the firmware's exit code
# becomes QEMU's), prints what the UART printed, and fails unless the exit status is EXPECT_EXIT
# and every regex matches the output.
foreach(var QEMU MACHINE ELF EXPECT_EXIT)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "run_qemu: ${var} not set")
    endif()
endforeach()
if(NOT TIMEOUT)
    set(TIMEOUT 60)
endif()
if(NOT WORKDIR)
    get_filename_component(WORKDIR ${ELF} DIRECTORY)
endif()
execute_process(
    COMMAND ${QEMU} -M ${MACHINE} -nographic -monitor none
            -semihosting-config enable=on,target=native -kernel ${ELF} ${EXTRA_ARGS}
    WORKING_DIRECTORY ${WORKDIR}
    INPUT_FILE /dev/null
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc
    TIMEOUT ${TIMEOUT})
message("---- UART (${MACHINE}) ----\n${out}---- end ----")
if(err)
    message("---- QEMU stderr ----\n${err}")
endif()
if(NOT "${rc}" STREQUAL "${EXPECT_EXIT}")
    message(FATAL_ERROR "run_qemu: exit status '${rc}', expected ${EXPECT_EXIT}")
endif()
string(REPLACE "@@" ";" EXPECT_REGEX "${EXPECT_REGEX}")
foreach(re IN LISTS EXPECT_REGEX)
    if(NOT out MATCHES "${re}")
        message(FATAL_ERROR "run_qemu: UART output does not match '${re}'")
    endif()
endforeach()
message(STATUS "run_qemu: exit ${rc} as expected, output matches")
