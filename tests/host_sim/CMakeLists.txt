# imu-sim library tests (parsers, importers, evaluation, decoding). Command-level tests that run
# the imu-sim binary are registered here too (add_test with $<TARGET_FILE:imu-sim>).
file(GLOB host_sim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(host_sim_test_sources)
    project_add_gtest(host_sim_tests SOURCES ${host_sim_test_sources} LIBS imu_sim_lib)
endif()
file(GLOB host_sim_cmake_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${host_sim_cmake_tests})
    include(${f})
endforeach()
