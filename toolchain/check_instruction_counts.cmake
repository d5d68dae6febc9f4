# cmake -DQEMU=... -DMACHINE=... -DELF=bench-fw.elf -DNM=arm-none-eabi-nm
#       "-DBUDGETS=classic=132@@robust=350" [-DENFORCE=ON] -P check_instruction_counts.cmake
# Runs the benchmark image with `-icount shift=10` (1 instruction = 1024 ns of virtual time), prints
# its report and each update function's code size, and fails when a budgeted variant is missing
# from the report or, with ENFORCE, when its mean instruction count exceeds the budget.
execute_process(
    COMMAND ${QEMU} -M ${MACHINE} -nographic -monitor none -icount shift=10
            -semihosting-config enable=on,target=native -kernel ${ELF}
    INPUT_FILE /dev/null OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 100)
message("${out}")
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "benchmark image exited with '${rc}': ${err}")
endif()
execute_process(COMMAND ${NM} -S --size-sort ${ELF} OUTPUT_VARIABLE symbols)
string(REGEX MATCHALL "[0-9a-f]+ [0-9a-f]+ [Tt] bench_update_[a-z_]+" sized "${symbols}")
foreach(entry IN LISTS sized)
    string(REGEX REPLACE "^[0-9a-f]+ ([0-9a-f]+) [Tt] bench_update_([a-z_]+)$" "\\1;\\2" parts "${entry}")
    list(GET parts 0 hex)
    list(GET parts 1 fn)
    math(EXPR bytes "0x${hex}")
    message("code size of the ${fn} update: ${bytes} bytes")
endforeach()

string(REPLACE "@@" ";" BUDGETS "${BUDGETS}")
set(failed "")
foreach(budget IN LISTS BUDGETS)
    string(REGEX REPLACE "=.*$" "" variant "${budget}")
    string(REGEX REPLACE "^.*=" "" limit "${budget}")
    if(NOT out MATCHES "bench ${variant}: mean=([0-9]+)")
        list(APPEND failed "${variant}: not in the report")
        continue()
    endif()
    set(mean ${CMAKE_MATCH_1})
    if(mean GREATER limit AND ENFORCE)
        list(APPEND failed "${variant}: ${mean} instructions per update, budget ${limit}")
    elseif(mean GREATER limit)
        message(WARNING "${variant}: ${mean} instructions per update, OVER the budget of ${limit}")
    else()
        message(STATUS "${variant}: ${mean} instructions per update (budget ${limit})")
    endif()
endforeach()
if(failed)
    list(JOIN failed "\n  " text)
    message(FATAL_ERROR "instruction budgets exceeded:\n  ${text}")
endif()
