# Board support and firmware images for the board chosen by FIRMWARE_BOARD (set by the preset).
include(Firmware)

set(FIRMWARE_BOARD "" CACHE STRING
    "stm32f411_blackpill, stm32f103_bluepill, qemu_netduinoplus2 or qemu_stm32vldiscovery")
set(FIRMWARE_LINKER_COMMON_DIR ${CMAKE_CURRENT_SOURCE_DIR}/common)

if(FIRMWARE_BOARD STREQUAL "stm32f411_blackpill")
    set(board_definition FIRMWARE_BOARD_STM32F411)
    set(board_ld stm32f411ce.ld)
    set(board_hal hal_stm32f4)
    set(board_openocd stm32f4x.cfg)
elseif(FIRMWARE_BOARD STREQUAL "stm32f103_bluepill")
    set(board_definition FIRMWARE_BOARD_STM32F103)
    set(board_ld stm32f103c8.ld)
    set(board_hal hal_stm32f1)
    set(board_openocd stm32f1x.cfg)
elseif(FIRMWARE_BOARD STREQUAL "qemu_netduinoplus2")
    set(board_ld stm32f405rg.ld)
    set(board_hal "")
    set(board_qemu_machine netduinoplus2)
elseif(FIRMWARE_BOARD STREQUAL "qemu_stm32vldiscovery")
    set(board_ld stm32f100rb.ld)
    set(board_hal "")
    set(board_qemu_machine stm32vldiscovery)
else()
    message(FATAL_ERROR "FIRMWARE_BOARD '${FIRMWARE_BOARD}' is not a known board (use a preset)")
endif()
message(STATUS "Firmware board: ${FIRMWARE_BOARD} (${ARM_CORE})")

# Boards without an FPU run the fixed-point filter: their images must not link soft-float. The
# single-precision FPU boards must not link soft double (settings are converted in float).
# Instruction budgets per update (qemu.instruction_counts measures each variant against its
# budget; docs/performance.md has the current counts).
if(ARM_HAS_FPU)
    set(soft_float_check NO_SOFT_DOUBLE)
    set(filter_definitions FIRMWARE_FILTER_FLOAT)
    set(instruction_budgets classic=132 robust=450)
else()
    set(soft_float_check NO_SOFT_FLOAT)
    set(filter_definitions FIRMWARE_FILTER_FIXED)
    if(ARM_CORE STREQUAL "cortex-m0")
        set(instruction_budgets classic-fixed=1500 robust-fixed=3600)
    else()
        set(instruction_budgets classic-fixed=450 robust-fixed=1100)
    endif()
endif()

# The board interface: the common accessors (and on the QEMU boards the common init and exit)
# over the objects of the board's board.cpp (common/board_state.hpp).
set(board_sources common/startup.cpp common/fault.cpp common/board_state.cpp common/mem.cpp
    ${FIRMWARE_BOARD}/board.cpp)
if(board_qemu_machine)
    list(APPEND board_sources common/qemu_board.cpp)
endif()
add_library(board_support OBJECT ${board_sources})
# memcpy/memset as real code, not LTO bytecode: calls to them appear only during code
# generation, after link-time optimisation would have discarded their unreferenced definitions.
set_source_files_properties(common/mem.cpp PROPERTIES COMPILE_OPTIONS -fno-lto)
target_link_libraries(board_support PUBLIC mpu6050_attitude::hal hal_cortex_m ${board_hal} PRIVATE mpu6050_attitude_warnings)
target_include_directories(board_support PUBLIC ${PROJECT_SOURCE_DIR})

set(board_linker_script ${CMAKE_CURRENT_SOURCE_DIR}/${FIRMWARE_BOARD}/${board_ld})
set(app_dir ${PROJECT_SOURCE_DIR}/firmware/app)
set(images_dir ${PROJECT_SOURCE_DIR}/firmware/images)

# imu-fw: the product image. On the real boards the application over I2C1; on the QEMU boards
# (no I2C model) the boot self-test, and replay-fw below runs the application on a trace.
if(board_qemu_machine)
    set(main_source ${images_dir}/boot_main.cpp)
else()
    set(main_source ${app_dir}/board_main.cpp)
endif()
add_firmware_image(imu-fw LINKER_SCRIPT ${board_linker_script} ${soft_float_check}
    SOURCES ${main_source}
    LIBS board_support firmware_app)
target_compile_definitions(imu-fw PRIVATE FIRMWARE_VERSION="${PROJECT_VERSION}"
                                          ${filter_definitions} ${board_definition})

# The size check can fail: the product image against a 1-byte budget must be refused.
add_test(NAME tooling.size_budget_refuses_an_image_over_budget
         COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DELF=$<TARGET_FILE:imu-fw>
                 -DMAX_FLASH=1 -DMAX_RAM=${FIRMWARE_MAX_RAM} -P ${FIRMWARE_TOOLS_DIR}/check_size.cmake)
set_tests_properties(tooling.size_budget_refuses_an_image_over_budget PROPERTIES
                     WILL_FAIL TRUE LABELS "firmware;size")

if(board_qemu_machine)
    find_program(QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
    add_qemu_test(qemu.boot IMAGE imu-fw MACHINE ${board_qemu_machine} EXPECT_EXIT 0
        EXPECT_REGEX "board: qemu-" "core: Cortex-M" "clock: [0-9]+ Hz"
                      "calibration record \\(RAM flash model\\): ok" "boot: PASS")

    add_firmware_image(fault-probe LINKER_SCRIPT ${board_linker_script} ${soft_float_check}
        SOURCES ${images_dir}/fault_probe_main.cpp
        LIBS board_support firmware_app)
    add_qemu_test(qemu.hardfault_reported IMAGE fault-probe MACHINE ${board_qemu_machine}
        EXPECT_EXIT 3 EXPECT_REGEX "\\*\\*\\* HardFault" "pc=0x[0-9A-F]+")

    # The whole stack over a register trace served by semihosting (imu-sim qemu, and the
    # bit-identity test against the host replay in tests/host_sim).
    add_firmware_image(replay-fw LINKER_SCRIPT ${board_linker_script} ${soft_float_check}
        SOURCES ${images_dir}/replay_main.cpp
        LIBS board_support firmware_app)
    target_compile_definitions(replay-fw PRIVATE ${filter_definitions})

    # Instruction counts of the filter updates (QEMU -icount), checked against their budgets.
    # A measurement image: the soft-float reference is allowed here, not in the product images.
    add_firmware_image(bench-fw LINKER_SCRIPT ${board_linker_script}
        SOURCES ${images_dir}/bench_main.cpp
        LIBS board_support firmware_app)
    target_compile_definitions(bench-fw PRIVATE ${filter_definitions})
    if(NOT ARM_HAS_FPU)
        target_compile_definitions(bench-fw PRIVATE FIRMWARE_BENCH_SOFT_FLOAT)
    endif()
    add_instruction_count_test(qemu.instruction_counts IMAGE bench-fw MACHINE ${board_qemu_machine}
        BUDGETS ${instruction_budgets})
else()
    set(dfu "")
    if(FIRMWARE_BOARD STREQUAL "stm32f411_blackpill")
        set(dfu DFU) # the F411 ROM bootloader speaks USB DFU
    endif()
    add_flash_targets(IMAGE imu-fw OPENOCD_TARGET ${board_openocd} ${dfu})
endif()

# The soft-float checks must be able to fail: an object with float arithmetic (no FPU) or
# double arithmetic (single-precision FPU), built for this core, has to be rejected.
if(ARM_HAS_FPU)
    set(probe softdouble_probe)
    set(probe_test tooling.soft_double_check_flags_double_code)
    set(probe_flag -DFORBID_SOFT_DOUBLE=ON)
    set(probe_finding "__aeabi_dmul \\(soft double\\)")
else()
    set(probe softfloat_probe)
    set(probe_test tooling.soft_float_check_flags_float_code)
    set(probe_flag -DFORBID_SOFT_FLOAT=ON)
    set(probe_finding "__aeabi_fmul \\(soft-float\\)")
endif()
add_library(${probe} OBJECT ${PROJECT_SOURCE_DIR}/tests/tooling/${probe}.cpp)
# Machine code, not LTO bytecode: the check reads the object's symbols.
set_target_properties(${probe} PROPERTIES INTERPROCEDURAL_OPTIMIZATION OFF)
add_test(NAME ${probe_test}
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_OBJECTS:${probe}> ${probe_flag}
                 -P ${FIRMWARE_TOOLS_DIR}/check_elf_symbols.cmake)
set_tests_properties(${probe_test} PROPERTIES
    PASS_REGULAR_EXPRESSION "forbidden symbols: .*${probe_finding}")
