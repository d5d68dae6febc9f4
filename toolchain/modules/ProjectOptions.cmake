# Compiler policy shared by every build (house style, Tooling).
include_guard(GLOBAL)

# The project's own warning set, applied with -Werror to the project's own targets only.
add_library(mpu6050_attitude_warnings INTERFACE)
target_compile_options(mpu6050_attitude_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Werror -Wconversion -Wsign-conversion -Wshadow -Wcast-align
    $<$<COMPILE_LANGUAGE:CXX>:-Wold-style-cast> -Wfloat-equal -Wundef -Wdouble-promotion)

# Where the code runs: on a bare-metal board (the arm-none-eabi toolchain files set
# CMAKE_SYSTEM_NAME Generic) or under an operating system: this host, or a Linux board reached by
# a cross compiler (toolchain/linux-*.cmake). CMAKE_CROSSCOMPILING tells neither: it is true for
# both cross builds. The board images and their HALs need the first; the host HALs and the
# tools need the second.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
    set(MPU6050_ATTITUDE_BARE_METAL TRUE)
else()
    set(MPU6050_ATTITUDE_BARE_METAL FALSE)
endif()

# Bit-identical float results on host and target: no fused multiply-add contraction.
add_compile_options(-ffp-contract=off)

if(NOT CMAKE_CROSSCOMPILING)
    option(SANITIZE "Build the host code with ASan + UBSan" OFF)
    if(SANITIZE)
        add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                            -fno-omit-frame-pointer)
        add_link_options(-fsanitize=address,undefined)
    endif()
    option(BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
endif()

# The recordings and golden files the tests read, kept in the repository with their provenance
# (tests/data/*/README.md); tests take the path from here, never a
# path climbing out of their own folder.
set(TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/tests/data")
