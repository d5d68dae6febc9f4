# cmake -DSOURCE_DIR=repo -DWORK_DIR=dir -DCONSUME=package|subdirectory|fetchcontent
#       [-DTOOLCHAIN=file]
#       -P run_consumer.cmake
# Builds tests/consumer as a user's project would. package: configures the library alone (no
# tools, tests or images), installs it into WORK_DIR/stage, checks the installed files, makes the
# cpack tarball, builds the program with pkg-config's flags (host), then finds it with
# find_package. subdirectory: add_subdirectory of SOURCE_DIR.
# fetchcontent: FetchContent from SOURCE_DIR's git repository at its HEAD commit (committed
# work only; skipped outside a git work tree).
# Without TOOLCHAIN the program runs and must print the right roll. Also checks that the README's
# "Use it in your project" example is tests/consumer/attitude.cpp, word for word.
foreach(v SOURCE_DIR WORK_DIR CONSUME)
    if(NOT DEFINED ${v})
        message(FATAL_ERROR "run_consumer.cmake: -D${v}=... is required")
    endif()
endforeach()

function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        list(JOIN ARGN " " cmd)
        message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
    endif()
    set(run_output "${out}" PARENT_SCOPE)
endfunction()

set(consumer_dir ${SOURCE_DIR}/tests/consumer)
file(READ ${consumer_dir}/attitude.cpp example)
file(READ ${SOURCE_DIR}/README.md readme)
string(FIND "${readme}" "```cpp\n${example}```" at)
if(at EQUAL -1)
    message(FATAL_ERROR "README.md does not show tests/consumer/attitude.cpp as its example")
endif()

file(REMOVE_RECURSE ${WORK_DIR})
set(common -G Ninja -DCMAKE_BUILD_TYPE=MinSizeRel)
if(TOOLCHAIN)
    list(APPEND common -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN})
endif()

if(CONSUME STREQUAL "package")
    set(stage ${WORK_DIR}/stage)
    run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/library ${common}
        -DMPU6050_ATTITUDE_BUILD_TOOLS=OFF -DMPU6050_ATTITUDE_BUILD_TESTS=OFF
        -DMPU6050_ATTITUDE_BUILD_FIRMWARE=OFF)
    run(${CMAKE_COMMAND} --build ${WORK_DIR}/library)
    run(${CMAKE_COMMAND} --install ${WORK_DIR}/library --prefix ${stage})
    foreach(f include/mpu6050_attitude/fusion/filter/robust.hpp
              include/mpu6050_attitude/drivers/mpu6050/mpu6050.hpp
              include/mpu6050_attitude/hal/i2c.hpp
              include/mpu6050_attitude/firmware/protocol/binary_frame.hpp
              lib/libmpu6050_attitude_hal_assert.a
              lib/cmake/mpu6050_attitude/mpu6050_attitude-config.cmake
              lib/cmake/mpu6050_attitude/mpu6050_attitude-config-version.cmake
              lib/pkgconfig/mpu6050_attitude.pc)
        if(NOT EXISTS ${stage}/${f})
            message(FATAL_ERROR "not installed: ${f}")
        endif()
    endforeach()
    # Host tools, the register model and the board code stay out of the package.
    foreach(f include/mpu6050_attitude/drivers/mpu6050/sim include/mpu6050_attitude/hal/host
              include/mpu6050_attitude/firmware/app bin)
        if(EXISTS ${stage}/${f})
            message(FATAL_ERROR "installed but not part of the library: ${f}")
        endif()
    endforeach()
    run(${CMAKE_CPACK_COMMAND} -G TGZ --config ${WORK_DIR}/library/CPackConfig.cmake)
    file(GLOB tarball ${WORK_DIR}/library/package/mpu6050_attitude-*.tar.gz)
    if(NOT tarball)
        message(FATAL_ERROR "cpack made no tarball in ${WORK_DIR}/library/package")
    endif()
    run(${CMAKE_COMMAND} -E tar tzf ${tarball})
    if(NOT run_output MATCHES "lib/cmake/mpu6050_attitude/mpu6050_attitude-config.cmake")
        message(FATAL_ERROR "${tarball} has no package config:\n${run_output}")
    endif()
    # pkg-config, for builds without CMake: the same program from the .pc file's flags.
    find_program(PKG_CONFIG pkg-config)
    if(PKG_CONFIG AND NOT TOOLCHAIN)
        set(ENV{PKG_CONFIG_PATH} ${stage}/lib/pkgconfig)
        run(${PKG_CONFIG} --cflags --libs mpu6050_attitude)
        string(STRIP "${run_output}" flags)
        separate_arguments(flags UNIX_COMMAND "${flags}")
        run(c++ ${consumer_dir}/attitude.cpp ${consumer_dir}/main.cpp ${flags}
            -o ${WORK_DIR}/consumer_pkg_config)
        run(${WORK_DIR}/consumer_pkg_config)
        if(NOT run_output MATCHES "roll (30\\.0|29\\.9)[0-9]* deg")
            message(FATAL_ERROR "the pkg-config build printed:\n${run_output}")
        endif()
        message("pkg-config build: ${run_output}")
    endif()
    # A cross build finds packages only under CMAKE_FIND_ROOT_PATH.
    set(find -DCMAKE_PREFIX_PATH=${stage} -DCMAKE_FIND_ROOT_PATH=${stage})
elseif(CONSUME STREQUAL "fetchcontent")
    execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse HEAD OUTPUT_VARIABLE head
                    OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc ERROR_QUIET)
    if(NOT rc EQUAL 0)
        message("SKIPPED: ${SOURCE_DIR} is not a git work tree")
        return()
    endif()
    set(find -DMPU6050_ATTITUDE_GIT_REPOSITORY=${SOURCE_DIR} -DMPU6050_ATTITUDE_GIT_TAG=${head})
else()
    set(find -DMPU6050_ATTITUDE_SOURCE_DIR=${SOURCE_DIR})
endif()

run(${CMAKE_COMMAND} -S ${consumer_dir} -B ${WORK_DIR}/consumer ${common} -DCONSUME=${CONSUME}
    ${find})
message("${run_output}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
if(TOOLCHAIN)
    message("built for ${TOOLCHAIN}: ${WORK_DIR}/consumer/consumer.elf (not run)")
else()
    run(${WORK_DIR}/consumer/consumer)
    message("${run_output}")
    if(NOT run_output MATCHES "roll (30\\.0|29\\.9)[0-9]* deg")
        message(FATAL_ERROR "unexpected output of the consumer program")
    endif()
endif()
