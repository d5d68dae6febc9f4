# libFuzzer harnesses (docs/reliability.md). Only in a clang build configured with -DFUZZ=ON
# (usually with -DSANITIZE=ON for ASan + UBSan):
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=clang \
#         -DCMAKE_CXX_COMPILER=clang++ -DFUZZ=ON -DSANITIZE=ON
#   ctest --test-dir build/fuzz -L fuzz
# Each ctest runs one harness for FUZZ_SECONDS on a scratch copy of its seed corpus
# (tests/fuzz/corpus/<harness>/), so the repository is never modified.
option(FUZZ "Build the libFuzzer harnesses (clang only)" OFF)
set(FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz ctest runs its harness")

if(FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # Coverage feedback from the host libraries the harnesses call (header-only code is
    # instrumented where the harness includes it).
    foreach(lib imu_sim_lib hal_host mpu6050_sim)
        if(TARGET ${lib})
            # clang's -Wdouble-promotion also flags float arguments in braced double initialisers
            # (host_sim/lib/filter_replay.cpp), which g++ accepts: a warning here, not an error.
            target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link
                                                  -Wno-error=double-promotion)
        endif()
    endforeach()

    set(harnesses trace_parser sample_csv sigrok_import frame_decoder text_decoder
                  command_parser driver filters)
    foreach(h ${harnesses})
        add_executable(fuzz_${h} fuzz_${h}.cpp)
        target_include_directories(fuzz_${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
        target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
        target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
        target_link_libraries(fuzz_${h} PRIVATE imu_sim_lib mpu6050_attitude_warnings)
        add_test(NAME fuzz.${h}
                 COMMAND ${CMAKE_COMMAND} -DHARNESS=$<TARGET_FILE:fuzz_${h}>
                         -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h}
                         -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch/${h}
                         -DSECONDS=${FUZZ_SECONDS}
                         -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
        set_tests_properties(fuzz.${h} PROPERTIES LABELS "fuzz" TIMEOUT 600)
    endforeach()
    # The fixed-point code also under clang's integer sanitizer: implicit truncating and
    # sign-changing conversions, shifts, division by zero (signed overflow is UBSan's already).
    # Unsigned wrap and unsigned shifts that drop bits are left out: the Q types' hot-path
    # + - * and shifts wrap through uint32 on purpose (defined behaviour, headroom argued in
    # fusion/fixed/q.hpp and each filter update).
    target_compile_options(fuzz_filters PRIVATE -fsanitize=integer
                           -fno-sanitize=unsigned-integer-overflow,unsigned-shift-base
                           -fno-sanitize-recover=integer)
    target_link_options(fuzz_filters PRIVATE -fsanitize=integer)
endif()
