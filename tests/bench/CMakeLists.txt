# Google Benchmark programs, one per area (bench_<area>.cpp), built by the host-release preset.
# Run them by hand: build/host-release/tests/bench/bench_<area>. They are not timed tests.
find_package(benchmark REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE) # bench_maths compares against Eigen
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE benchmark::benchmark benchmark::benchmark_main
                                          mpu6050_attitude_warnings imu_sim_lib mpu6050_attitude::fusion Eigen3::Eigen)
    target_compile_definitions(${name} PRIVATE TEST_DATA_DIR="${TEST_DATA_DIR}")
endforeach()
