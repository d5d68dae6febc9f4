# cmake -DSIZE=arm-none-eabi-size -DELF=image.elf -DMAX_FLASH=bytes -DMAX_RAM=bytes
#       -P check_size.cmake
# The flash and static RAM of a firmware image against its budget (issue 6: the Cortex-M4F
# application at most 16 KB of flash and 4 KB of static RAM). Flash: every section loaded from
# flash (.isr_vector, .text, .ARM.exidx, .init_array, .data's initial values); static RAM: .data
# and .bss. The stack reservation is not static data: its own check is toolchain/check_stack.sh.
cmake_policy(SET CMP0057 NEW) # if(IN_LIST) in script mode
foreach(var SIZE ELF MAX_FLASH MAX_RAM)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "check_size: ${var} not set")
    endif()
endforeach()
execute_process(COMMAND ${SIZE} -A ${ELF} OUTPUT_VARIABLE table RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check_size: ${SIZE} failed on ${ELF}: ${err}")
endif()
set(flash 0)
set(ram 0)
set(seen "")
string(REPLACE "\n" ";" lines "${table}")
foreach(line IN LISTS lines)
    if(line MATCHES "^(\\.[A-Za-z_.]+) +([0-9]+) +[0-9]+")
        set(section ${CMAKE_MATCH_1})
        set(bytes ${CMAKE_MATCH_2})
        if(section MATCHES "^\\.(isr_vector|text|ARM\\.exidx|init_array|data)$")
            math(EXPR flash "${flash} + ${bytes}")
            list(APPEND seen ${section})
        endif()
        if(section MATCHES "^\\.(data|bss)$")
            math(EXPR ram "${ram} + ${bytes}")
        endif()
    endif()
endforeach()
if(NOT ".text" IN_LIST seen)
    message(FATAL_ERROR "check_size: no .text section in ${ELF}:\n${table}")
endif()
message(STATUS "${ELF}: flash ${flash} B (budget ${MAX_FLASH}), static RAM ${ram} B "
               "(budget ${MAX_RAM})")
if(flash GREATER MAX_FLASH OR ram GREATER MAX_RAM)
    message(FATAL_ERROR "check_size: over budget: flash ${flash} of ${MAX_FLASH} B, "
                        "static RAM ${ram} of ${MAX_RAM} B")
endif()
