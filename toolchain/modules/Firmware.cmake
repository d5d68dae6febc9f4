# Firmware image helpers: ELF + .bin + .hex + map file, memory use printed at every build, the
# forbidden-symbol check as a ctest test, QEMU runs that check UART output AND exit code, and
# flash targets for the real boards.
include_guard(GLOBAL)

set(FIRMWARE_TOOLS_DIR ${CMAKE_CURRENT_LIST_DIR}/..)
set(FIRMWARE_MAX_FLASH 32768 CACHE STRING "Flash budget of every firmware image, bytes")
set(FIRMWARE_MAX_RAM 8192 CACHE STRING "Static RAM budget of every firmware image, bytes")

# add_firmware_image(NAME LINKER_SCRIPT file SOURCES ... LIBS ... [NO_SOFT_FLOAT | NO_SOFT_DOUBLE])
function(add_firmware_image name)
    cmake_parse_arguments(ARG "NO_SOFT_FLOAT;NO_SOFT_DOUBLE" "LINKER_SCRIPT" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} mpu6050_attitude_warnings)
    get_filename_component(script_dir ${ARG_LINKER_SCRIPT} DIRECTORY)
    target_link_options(${name} PRIVATE
        -T${ARG_LINKER_SCRIPT} -L${script_dir} -L${FIRMWARE_LINKER_COMMON_DIR}
        -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map -Wl,--cref)
    set_target_properties(${name} PROPERTIES
        LINK_DEPENDS "${ARG_LINKER_SCRIPT};${FIRMWARE_LINKER_COMMON_DIR}/sections.ld")
    add_custom_command(TARGET ${name} POST_BUILD
        COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}> $<TARGET_FILE_DIR:${name}>/${name}.bin
        COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:${name}> $<TARGET_FILE_DIR:${name}>/${name}.hex
        COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}>
        COMMENT "${name}: .bin, .hex and .map written"
        VERBATIM)

    # Firmware must not link the heap, exceptions, guarded statics or printf (or, where asked,
    # any soft-float routine, or on a single-precision FPU any double routine): a test of the
    # ELF's symbols.
    add_test(NAME ${name}.symbols
             COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:${name}>
                     -DFORBID_SOFT_FLOAT=${ARG_NO_SOFT_FLOAT}
                     -DFORBID_SOFT_DOUBLE=${ARG_NO_SOFT_DOUBLE}
                     -P ${FIRMWARE_TOOLS_DIR}/check_elf_symbols.cmake)
    set_tests_properties(${name}.symbols PROPERTIES LABELS "firmware;symbols")

    # Every board image fits the smallest supported part (the 64 KB STM32F103C8) with room for
    # the user's own code: at most FIRMWARE_MAX_FLASH of flash and FIRMWARE_MAX_RAM of static RAM
    # (the test prints the margins).
    add_test(NAME ${name}.size_budget
             COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DELF=$<TARGET_FILE:${name}>
                     -DMAX_FLASH=${FIRMWARE_MAX_FLASH} -DMAX_RAM=${FIRMWARE_MAX_RAM}
                     -P ${FIRMWARE_TOOLS_DIR}/check_size.cmake)
    set_tests_properties(${name}.size_budget PROPERTIES LABELS "firmware;size")
endfunction()

# add_qemu_test(NAME IMAGE target MACHINE m EXPECT_EXIT code EXPECT_REGEX regex...)
# Passes only when the UART output matches every regex AND QEMU's exit status equals the
# firmware's expected exit code (PASS_REGULAR_EXPRESSION alone would ignore the exit code).
function(add_qemu_test name)
    cmake_parse_arguments(ARG "" "IMAGE;MACHINE;EXPECT_EXIT;TIMEOUT" "EXPECT_REGEX" ${ARGN})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 60)
    endif()
    list(JOIN ARG_EXPECT_REGEX "@@" regexes) # a list cannot cross the -D boundary intact
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DMACHINE=${ARG_MACHINE}
                     -DELF=$<TARGET_FILE:${ARG_IMAGE}> -DEXPECT_EXIT=${ARG_EXPECT_EXIT}
                     "-DEXPECT_REGEX=${regexes}" -DTIMEOUT=${ARG_TIMEOUT}
                     -P ${FIRMWARE_TOOLS_DIR}/run_qemu.cmake)
    set_tests_properties(${name} PROPERTIES LABELS "firmware;qemu" TIMEOUT ${ARG_TIMEOUT})
endfunction()

# add_flash_targets(IMAGE target OPENOCD_TARGET cfg [DFU])
# `flash` (st-flash over an ST-Link), `flash-openocd`, and with DFU `flash-dfu` (ROM bootloader
# over USB, Black Pill: hold BOOT0, tap NRST). Not run in CI: no board is attached there.
function(add_flash_targets)
    cmake_parse_arguments(ARG "DFU" "IMAGE;OPENOCD_TARGET" "" ${ARGN})
    set(bin $<TARGET_FILE_DIR:${ARG_IMAGE}>/${ARG_IMAGE}.bin)
    add_custom_target(flash
        COMMAND st-flash --reset write ${bin} 0x08000000
        DEPENDS ${ARG_IMAGE} COMMENT "st-flash: writing ${ARG_IMAGE}.bin at 0x08000000" VERBATIM)
    add_custom_target(flash-openocd
        COMMAND openocd -f interface/stlink.cfg -f target/${ARG_OPENOCD_TARGET}
                -c "program $<TARGET_FILE:${ARG_IMAGE}> verify reset exit"
        DEPENDS ${ARG_IMAGE} COMMENT "openocd: programming ${ARG_IMAGE}" VERBATIM)
    if(ARG_DFU)
        add_custom_target(flash-dfu
            COMMAND dfu-util -a 0 -s 0x08000000:leave -D ${bin}
            DEPENDS ${ARG_IMAGE} COMMENT "dfu-util: writing ${ARG_IMAGE}.bin" VERBATIM)
    endif()
endfunction()

# add_instruction_count_test(NAME IMAGE target MACHINE m BUDGETS name=max...)
# Runs a benchmark image under `qemu -icount shift=10`, prints every variant's instructions per
# update and code size, and fails when a budgeted variant is missing or, with
# FIRMWARE_ENFORCE_BUDGETS, when a mean exceeds its budget (the counts are deterministic).
# Enforced on every core (Cortex-M4F, M3 and the ARMv6-M build); -DFIRMWARE_ENFORCE_BUDGETS=OFF
# reports without failing, e.g. while an optimisation is in progress.
option(FIRMWARE_ENFORCE_BUDGETS "Fail qemu.instruction_counts when a budget is exceeded" ON)
function(add_instruction_count_test name)
    cmake_parse_arguments(ARG "" "IMAGE;MACHINE" "BUDGETS" ${ARGN})
    list(JOIN ARG_BUDGETS "@@" budgets)
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DMACHINE=${ARG_MACHINE}
                     -DELF=$<TARGET_FILE:${ARG_IMAGE}> -DNM=${CMAKE_NM} "-DBUDGETS=${budgets}"
                     -DENFORCE=${FIRMWARE_ENFORCE_BUDGETS}
                     -P ${FIRMWARE_TOOLS_DIR}/check_instruction_counts.cmake)
    set_tests_properties(${name} PROPERTIES LABELS "firmware;qemu;perf" TIMEOUT 120)
endfunction()
