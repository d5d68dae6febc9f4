# cmake -DNM=arm-none-eabi-nm -DELF=image.elf [-DFORBID_SOFT_FLOAT=ON] [-DFORBID_SOFT_DOUBLE=ON]
#       -P check_elf_symbols.cmake
# Fails when the ELF (or object) defines or references a symbol firmware must not have: the heap
# (malloc, free, operator new/delete), exceptions (__cxa_throw...), guarded statics
# (__cxa_guard_*), printf-family formatting, and with FORBID_SOFT_FLOAT any soft-float routine
# (__aeabi_f*/__aeabi_d*, libgcc's __addsf3 family), with FORBID_SOFT_DOUBLE any double-precision
# routine (on a single-precision FPU every double operation is a soft-float call).
foreach(var NM ELF)
    if(NOT ${var})
        message(FATAL_ERROR "check_elf_symbols: ${var} not set")
    endif()
endforeach()
execute_process(COMMAND ${NM} -C ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check_elf_symbols: ${NM} failed on ${ELF}: ${err}")
endif()

set(forbidden
    "malloc" "_malloc_r" "free" "_free_r" "calloc" "_calloc_r" "realloc" "_realloc_r" "_sbrk"
    "operator new" "operator delete"
    "__cxa_throw" "__cxa_allocate_exception" "__cxa_begin_catch" "__gxx_personality_v0"
    "__cxa_guard_acquire" "__cxa_guard_release"
    "printf" "iprintf" "_printf_r" "vfprintf" "_vfprintf_r" "_vfiprintf_r" "sprintf" "snprintf"
    "puts" "_puts_r")
set(found "")
string(REPLACE "\n" ";" lines "${symbols}")
foreach(line IN LISTS lines)
    # nm -C lines: "[address] TYPE name"; the name is everything after the type letter.
    if(NOT line MATCHES "^[0-9a-fA-F ]* [A-Za-z] (.+)$")
        continue()
    endif()
    set(name "${CMAKE_MATCH_1}")
    foreach(f IN LISTS forbidden)
        if(name STREQUAL f OR name MATCHES "^${f}\\(")
            list(APPEND found "${name}")
        endif()
    endforeach()
    if(FORBID_SOFT_FLOAT AND name MATCHES
       "^(__aeabi_[fd](add|sub|rsub|mul|div|cmp.*|2.*|neg)|__aeabi_[iul]*2[fd]|__(add|sub|mul|div|neg)[sd]f3|__(fix|float).*[sd]f.*|__extendsfdf2|__truncdfsf2|sqrtf?)$")
        list(APPEND found "${name} (soft-float)")
    endif()
    if(FORBID_SOFT_DOUBLE AND name MATCHES
       "^(__aeabi_d(add|sub|rsub|mul|div|cmp.*|2.*|neg)|__aeabi_[iuf]*l?2d|__(add|sub|mul|div|neg)df3|__(fix|float).*df.*|__extendsfdf2|__truncdfsf2|__(eq|ne|lt|le|gt|ge|un)df2)$")
        list(APPEND found "${name} (soft double)")
    endif()
endforeach()

if(found)
    list(REMOVE_DUPLICATES found)
    list(JOIN found ", " found_text)
    message(FATAL_ERROR "${ELF}: forbidden symbols: ${found_text}")
endif()
message(STATUS "${ELF}: no forbidden symbols")
