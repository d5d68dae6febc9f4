// QEMU stm32vldiscovery (STM32F100, Cortex-M3; also runs the ARMv6-M builds). QEMU models no
// RCC, GPIO or baud timing: the clock tree is skipped and the core runs at the 24 MHz the machine
// models. The run ends through semihosting, so QEMU exits with the firmware's code.
#include "firmware/boards/board.hpp"
#include "firmware/boards/common/vector_table.hpp"
#include "hal/semihosting/semihosting.hpp"

namespace board {
namespace {
constexpr std::uintptr_t USART1_BASE = 0x40013800;
constexpr std::uint32_t kCoreClockHz = 24'000'000;
#if defined(__ARM_ARCH_6M__)
constexpr Identity kIdentity{"qemu-stm32vldiscovery", "STM32F100", "Cortex-M0 code (ARMv6-M)",
                             true};
#else
constexpr Identity kIdentity{"qemu-stm32vldiscovery", "STM32F100", "Cortex-M3", true};
#endif

hal::stm32::Usart g_console{USART1_BASE};
hal::cortex_m::SysTickClock g_clock;
constexpr hal::stm32::ClockTree kTree{hal::stm32::ClockSource::Emulated,
                                      hal::stm32::ClockFault::None, kCoreClockHz, kCoreClockHz,
                                      kCoreClockHz};
} // namespace

// STM32F100 value line: 56 device interrupt vectors (RM0041 Table 55, positions 0..55 incl. TIM7).
__attribute__((section(".isr_vector"), used)) const VectorTable<56> g_vectors =
    make_vector_table<56>();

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
