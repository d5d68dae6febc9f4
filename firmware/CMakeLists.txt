# firmware: the only place that wires parts together: boards (startup, vectors, linker scripts,
# clocks, pins), the application loop and the output protocol.

# The portable part (protocol, application loop): header-only, linked by the boards and by the
# host replay alike.
add_library(firmware_app INTERFACE)
target_include_directories(firmware_app INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(firmware_app INTERFACE fusion hal mpu6050)

if(CMAKE_CROSSCOMPILING)
    add_subdirectory(boards)
endif()
