# Cortex-M core peripherals (SysTick, SCB). Target builds only; the pure arithmetic
# (systick_math.hpp) is header-only and host-tested.
if(CMAKE_CROSSCOMPILING)
    add_library(hal_cortex_m STATIC systick.cpp)
    target_link_libraries(hal_cortex_m PUBLIC hal PRIVATE project_warnings)
endif()
