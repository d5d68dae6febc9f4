# A user's project using the library, in one of three ways (-DCONSUME=...): `package`,
# find_package(mpu6050_attitude CONFIG) from an installed prefix; `subdirectory`,
# add_subdirectory of a source tree (MPU6050_ATTITUDE_SOURCE_DIR); `fetchcontent`, FetchContent
# from a git repository (MPU6050_ATTITUDE_GIT_REPOSITORY at MPU6050_ATTITUDE_GIT_TAG). The program is the README's
# example (attitude.cpp) over a simulated platform (main.cpp); the test runs the host build; for
# a bare-metal target the same program is linked with newlib's stubs and no startup file (a real
# board has its own vector table, linker script and platform functions).
cmake_minimum_required(VERSION 3.25)
project(consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(CONSUME package CACHE STRING "package, subdirectory or fetchcontent")
if(CONSUME STREQUAL "package")
    find_package(mpu6050_attitude 0.1 CONFIG REQUIRED)
    message(STATUS "mpu6050_attitude ${mpu6050_attitude_VERSION} from ${mpu6050_attitude_DIR}")
elseif(CONSUME STREQUAL "subdirectory")
    add_subdirectory(${MPU6050_ATTITUDE_SOURCE_DIR} mpu6050_attitude)
elseif(CONSUME STREQUAL "fetchcontent")
    include(FetchContent)
    FetchContent_Declare(mpu6050_attitude GIT_REPOSITORY ${MPU6050_ATTITUDE_GIT_REPOSITORY}
                         GIT_TAG ${MPU6050_ATTITUDE_GIT_TAG})
    FetchContent_MakeAvailable(mpu6050_attitude)
else()
    message(FATAL_ERROR "CONSUME must be package, subdirectory or fetchcontent, not '${CONSUME}'")
endif()
if(TARGET imu-sim OR TARGET imu-fw OR TARGET fusion_tests)
    message(FATAL_ERROR "the source tree made more than the libraries")
endif()

add_executable(consumer attitude.cpp main.cpp)
target_link_libraries(consumer PRIVATE mpu6050_attitude::driver mpu6050_attitude::fusion
                                       mpu6050_attitude::protocol)
target_compile_options(consumer PRIVATE -Wall -Wextra -Werror)
if(CMAKE_CROSSCOMPILING)
    target_link_options(consumer PRIVATE --specs=nosys.specs -Wl,-e,main)
endif()
