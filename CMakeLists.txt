cmake_minimum_required(VERSION 3.25)

# The version comes from the newest release tag (vMAJOR.MINOR.PATCH) of a git work tree; a source
# tree without git or without a tag is this fallback.
set(mpu6050_attitude_fallback_version 0.1.0)
include(${CMAKE_CURRENT_LIST_DIR}/toolchain/modules/GitVersion.cmake)
git_release_version(mpu6050_attitude_version ${CMAKE_CURRENT_LIST_DIR}
                    ${mpu6050_attitude_fallback_version})

project(mpu6050_attitude VERSION ${mpu6050_attitude_version}
        DESCRIPTION "MPU-6050 attitude estimation firmware" LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# What is built besides the libraries. As the top-level project: everything. From
# add_subdirectory or FetchContent: the libraries only (fusion, driver, protocol, HAL interfaces).
option(MPU6050_ATTITUDE_BUILD_TOOLS "Build imu-sim and the host HALs (host builds)"
       ${PROJECT_IS_TOP_LEVEL})
option(MPU6050_ATTITUDE_BUILD_TESTS "Build the host tests (needs the tools)" ${PROJECT_IS_TOP_LEVEL})
option(MPU6050_ATTITUDE_BUILD_FIRMWARE "Build the board images (cross builds with FIRMWARE_BOARD)"
       ${PROJECT_IS_TOP_LEVEL})
option(MPU6050_ATTITUDE_INSTALL "Generate the install and package rules" ${PROJECT_IS_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/toolchain/modules)
include(ProjectOptions)
if(MPU6050_ATTITUDE_BUILD_TESTS AND NOT MPU6050_ATTITUDE_BUILD_TOOLS AND
   NOT MPU6050_ATTITUDE_BARE_METAL)
    message(FATAL_ERROR "MPU6050_ATTITUDE_BUILD_TESTS needs MPU6050_ATTITUDE_BUILD_TOOLS")
endif()

if(PROJECT_IS_TOP_LEVEL)
    enable_testing()
endif()

# Firmware-linked layers: build the same on host and target.
add_subdirectory(fusion)
add_subdirectory(hal)
add_subdirectory(drivers)

# Board images for a bare-metal target; on a hosted one (a PC, a Raspberry Pi) the host HALs,
# the host app and the tests.
add_subdirectory(firmware)
if(NOT MPU6050_ATTITUDE_BARE_METAL AND MPU6050_ATTITUDE_BUILD_TOOLS)
    add_subdirectory(host_sim)
endif()
if(NOT MPU6050_ATTITUDE_BARE_METAL AND MPU6050_ATTITUDE_BUILD_TESTS)
    add_subdirectory(tests)
endif()

if(MPU6050_ATTITUDE_INSTALL)
    include(Package)
endif()
