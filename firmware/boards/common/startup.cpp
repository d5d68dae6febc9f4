// Reset handler and default exception handlers shared by every board.
#include <cstdint>

#include "firmware/boards/board.hpp"
#include "hal/cortex_m/scb.hpp"

extern "C" {
// Linker script symbols (firmware/boards/common/sections.ld).
extern std::uint32_t _sidata[];
extern std::uint32_t _sdata[];
extern std::uint32_t _edata[];
extern std::uint32_t _sbss[];
extern std::uint32_t _ebss[];
using InitFunction = void (*)();
extern InitFunction __init_array_start[];
extern InitFunction __init_array_end[];

// Plain word loops: the compiler must not turn them into memcpy/memset calls before .data exists.
__attribute__((optimize("no-tree-loop-distribute-patterns"), noreturn)) void Reset_Handler() {
    // The FPU first, before any code that might use a floating-point register.
    hal::cortex_m::enable_fpu();
    for (std::uint32_t *src = _sidata, *dst = _sdata; dst < _edata; ++src, ++dst) {
        *dst = *src;
    }
    for (std::uint32_t* dst = _sbss; dst < _ebss; ++dst) {
        *dst = 0;
    }
    // cppcheck-suppress comparePointers ; the linker defines both ends of one array
    for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) {
        (*f)();
    }
    board::exit(app_main());
}
}
