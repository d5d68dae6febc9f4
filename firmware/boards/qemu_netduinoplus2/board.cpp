// QEMU netduinoplus2 (STM32F405, Cortex-M4F): the board's objects; init() and exit() are the
// common QEMU ones (common/qemu_board.cpp). The core runs at the 168 MHz the machine models for
// SysTick.
#include "firmware/boards/common/board_state.hpp"
#include "firmware/boards/common/vector_table.hpp"

namespace board {
namespace {
constexpr std::uintptr_t USART1_BASE = 0x40011000;
constexpr std::uint32_t kCoreClockHz = 168'000'000;
} // namespace

namespace detail {
const Identity kIdentity{"qemu-netduinoplus2", "STM32F405", "Cortex-M4F", true};

hal::stm32::Usart g_console{USART1_BASE};
hal::cortex_m::SysTickClock g_clock;
// The tree a real STM32F405 runs at 168 MHz: APB1 /4, APB2 /2 (RM0090 §6.3.3).
hal::stm32::ClockTree g_tree{hal::stm32::ClockSource::Emulated, hal::stm32::ClockFault::None,
                             kCoreClockHz, kCoreClockHz / 4U, kCoreClockHz / 2U};
} // namespace detail

// STM32F405: 82 device interrupt vectors (RM0090 Table 61, positions 0..81).
__attribute__((section(".isr_vector"), used)) const VectorTable<82> g_vectors =
    make_vector_table<82>();

} // namespace board
