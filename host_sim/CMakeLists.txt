# host_sim: the firmware libraries linked on a PC over host HAL implementations, and imu-sim.
# lib/ holds the reusable host code (parsers, importers, evaluation); each imu-sim subcommand is
# one cmd_<name>.cpp that registers itself. Both are globbed so parts can be added independently.
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED) # eval --json (Debian nlohmann-json3-dev)

file(GLOB imu_sim_lib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cpp)
add_library(imu_sim_lib STATIC ${imu_sim_lib_sources})
target_include_directories(imu_sim_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(imu_sim_lib PUBLIC mpu6050_attitude::fusion mpu6050_attitude::hal mpu6050_attitude::driver ZLIB::ZLIB PRIVATE mpu6050_attitude_warnings)
if(TARGET hal_host)
    target_link_libraries(imu_sim_lib PUBLIC hal_host mpu6050_sim)
endif()
if(TARGET firmware_app)
    target_link_libraries(imu_sim_lib PUBLIC firmware_app)
endif()
# `imu-sim live`: the application over i2c-dev (hal/linux, Linux only).
target_link_libraries(imu_sim_lib PUBLIC mpu6050_attitude::hal_linux)

file(GLOB imu_sim_cmd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(imu-sim main.cpp ${imu_sim_cmd_sources})
target_link_libraries(imu-sim PRIVATE imu_sim_lib nlohmann_json::nlohmann_json mpu6050_attitude_warnings)
# imu-sim qemu finds the replay images of the QEMU presets under this tree's build/.
target_compile_definitions(imu-sim PRIVATE IMU_SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# `imu-sim --version`: the git description, regenerated at every build (written only on change)
# and once at configure time, so that tools reading compile_commands.json (clang-tidy) find it.
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                        -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/imu_sim_version.hpp
                        -DFALLBACK=${PROJECT_VERSION}
                        -P ${PROJECT_SOURCE_DIR}/toolchain/write_version.cmake)
add_custom_target(imu_sim_version
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/imu_sim_version.hpp
            -DFALLBACK=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/toolchain/write_version.cmake
    BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/imu_sim_version.hpp
    COMMENT "imu-sim version from git")
add_dependencies(imu-sim imu_sim_version)
target_include_directories(imu-sim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# `imu-sim view` serves the viewer page (host_sim/viewer/) from a copy embedded at build time,
# so an installed imu-sim needs no source tree; a change to a page file rebuilds it.
file(GLOB_RECURSE viewer_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/viewer
     ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*)
list(FILTER viewer_files EXCLUDE REGEX "\\.md$")
list(SORT viewer_files)
list(TRANSFORM viewer_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/ OUTPUT_VARIABLE viewer_paths)
string(REPLACE ";" "|" viewer_list "${viewer_files}")
set(viewer_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_assets.cpp)
add_custom_command(OUTPUT ${viewer_assets_cpp}
    COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/viewer "-DFILES=${viewer_list}"
            -DOUT=${viewer_assets_cpp} -DNAMESPACE=imu_sim::viewer
            -DHEADER=host_sim/viewer_assets.hpp -P ${PROJECT_SOURCE_DIR}/toolchain/embed_files.cmake
    DEPENDS ${viewer_paths} ${PROJECT_SOURCE_DIR}/toolchain/embed_files.cmake
    COMMENT "Embedding the viewer page (host_sim/viewer) in imu-sim" VERBATIM)
target_sources(imu-sim PRIVATE ${viewer_assets_cpp})
find_package(Threads REQUIRED) # view decodes a live port on a thread of its own
target_link_libraries(imu-sim PRIVATE Threads::Threads)
