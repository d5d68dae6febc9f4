# firmware: the only place that wires parts together: boards (startup, vectors, linker scripts,
# clocks, pins), the application loop and the output protocol.
if(CMAKE_CROSSCOMPILING)
    add_subdirectory(boards)
endif()
