# Madgwick filter tests (fusion/filter, fusion/fixed): guards, convergence, closed-form rotations,
# bias estimation (synthetic and the real static MPU-6050 log), fixed point against float.
find_package(Eigen3 REQUIRED NO_MODULE)
file(GLOB filter_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
project_add_gtest(filter_tests SOURCES ${filter_test_sources} LIBS mpu6050_attitude::fusion imu_sim_lib Eigen3::Eigen)
