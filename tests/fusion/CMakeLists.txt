# Orientation maths tests (fusion/), with Eigen as the independent oracle.
find_package(Eigen3 REQUIRED NO_MODULE)
file(GLOB fusion_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(fusion_test_sources)
    project_add_gtest(fusion_tests SOURCES ${fusion_test_sources} LIBS mpu6050_attitude::fusion Eigen3::Eigen)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/filter/CMakeLists.txt)
    add_subdirectory(filter)
endif()
