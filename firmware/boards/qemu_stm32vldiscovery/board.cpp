// QEMU stm32vldiscovery (STM32F100, Cortex-M3; also runs the ARMv6-M builds): the board's objects;
// init() and exit() are the common QEMU ones (common/qemu_board.cpp). The core runs at the 24 MHz
// the machine models.
#include "firmware/boards/common/board_state.hpp"
#include "firmware/boards/common/vector_table.hpp"

namespace board {
namespace {
constexpr std::uintptr_t USART1_BASE = 0x40013800;
constexpr std::uint32_t kCoreClockHz = 24'000'000;
} // namespace

namespace detail {
#if defined(__ARM_ARCH_6M__)
const Identity kIdentity{"qemu-stm32vldiscovery", "STM32F100", "Cortex-M0 code (ARMv6-M)", true};
#else
const Identity kIdentity{"qemu-stm32vldiscovery", "STM32F100", "Cortex-M3", true};
#endif

hal::stm32::Usart g_console{USART1_BASE};
hal::cortex_m::SysTickClock g_clock;
hal::stm32::ClockTree g_tree{hal::stm32::ClockSource::Emulated, hal::stm32::ClockFault::None,
                             kCoreClockHz, kCoreClockHz, kCoreClockHz};
} // namespace detail

// STM32F100 value line: 56 device interrupt vectors (RM0041 Table 55, positions 0..55 incl. TIM7).
__attribute__((section(".isr_vector"), used)) const VectorTable<56> g_vectors =
    make_vector_table<56>();

} // namespace board
