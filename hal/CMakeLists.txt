# hal: interfaces (I2C bus, UART byte sink, clock, Result) and their implementations per target.
add_library(hal INTERFACE)
target_include_directories(hal INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(hal INTERFACE cxx_std_17)

# Each implementation folder decides for itself whether it builds for the current target.
foreach(impl host cortex_m stm32 stm32f4 stm32f1 semihosting)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${impl}/CMakeLists.txt)
        add_subdirectory(${impl})
    endif()
endforeach()
