// QEMU netduinoplus2 (STM32F405, Cortex-M4F). QEMU models no RCC, GPIO or baud timing: the clock
// tree is skipped and the core runs at the 168 MHz the machine models for SysTick. The run ends
// through semihosting, so QEMU exits with the firmware's code.
#include "firmware/boards/board.hpp"
#include "firmware/boards/common/vector_table.hpp"
#include "hal/semihosting/semihosting.hpp"

namespace board {
namespace {
constexpr std::uintptr_t USART1_BASE = 0x40011000;
constexpr std::uint32_t kCoreClockHz = 168'000'000;
constexpr Identity kIdentity{"qemu-netduinoplus2", "STM32F405", "Cortex-M4F", true};

hal::stm32::Usart g_console{USART1_BASE};
hal::cortex_m::SysTickClock g_clock;
// The tree a real STM32F405 runs at 168 MHz: APB1 /4, APB2 /2 (RM0090 §6.3.3).
constexpr hal::stm32::ClockTree kTree{hal::stm32::ClockSource::Emulated,
                                      hal::stm32::ClockFault::None, kCoreClockHz, kCoreClockHz / 4U,
                                      kCoreClockHz / 2U};
} // namespace

// STM32F405: 82 device interrupt vectors (RM0090 Table 61, positions 0..81).
__attribute__((section(".isr_vector"), used)) const VectorTable<82> g_vectors =
    make_vector_table<82>();

const Identity& identity() {
    return kIdentity;
}
const hal::stm32::ClockTree& clock_tree() {
    return kTree;
}
hal::stm32::Usart& console() {
    return g_console;
}
hal::cortex_m::SysTickClock& clock() {
    return g_clock;
}

void init() {
    (void)g_clock.start(kTree.sysclk_hz);
    (void)g_console.configure(kTree.apb2_hz, kConsoleBaud);
}

void exit(int code) {
    hal::semihosting::exit(code);
}

} // namespace board
