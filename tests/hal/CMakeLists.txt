# HAL tests: host buses (replay, register model, recorder, fault injection).
file(GLOB hal_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(hal_test_sources)
    project_add_gtest(hal_tests SOURCES ${hal_test_sources} LIBS imu_sim_lib hal)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stm32/CMakeLists.txt)
    add_subdirectory(stm32)
endif()
