// Blue Pill (STM32F103C8T6): HSE 8 MHz -> 72 MHz, console on USART1 PA9 (TX) / PA10 (RX), the
// default (unremapped) pins (RM0008 §9.3.8).
#include "firmware/boards/common/board_state.hpp"
#include "firmware/boards/common/vector_table.hpp"
#include "hal/cortex_m/mmio.hpp"
#include "hal/stm32f1/clock.hpp"
#include "hal/stm32f1/gpio.hpp"
#include "hal/stm32f1/rcc.hpp"

namespace board {
namespace {
constexpr std::uintptr_t USART1_BASE = 0x40013800;
} // namespace

namespace detail {
const Identity kIdentity{"stm32f103-bluepill", "STM32F103C8", "Cortex-M3", false};

hal::stm32::Usart g_console{USART1_BASE};
hal::cortex_m::SysTickClock g_clock;
hal::stm32::ClockTree g_tree{hal::stm32::ClockSource::Hsi, hal::stm32::ClockFault::None,
                             hal::stm32f1::kHsiHz, hal::stm32f1::kHsiHz, hal::stm32f1::kHsiHz};
} // namespace detail

// The system vectors only: no device interrupt is enabled (vector_table.hpp).
__attribute__((section(".isr_vector"), used)) const SystemOnlyVectorTable g_vectors =
    kSystemVectors;

void init() {
    using namespace detail;
    using namespace hal::stm32f1;
    g_tree = configure_clock_tree(kBluePillHseHz, kBluePillPllMul);
    (void)g_clock.start(g_tree.sysclk_hz);

    hal::mmio::reg32(RCC_APB2ENR) |= RCC_APB2ENR_IOPAEN | RCC_APB2ENR_AFIOEN | RCC_APB2ENR_USART1EN;
    (void)hal::mmio::read(RCC_APB2ENR);
    gpio::configure(gpio::GPIOA, 9, gpio::Mode::AlternatePushPull);
    gpio::write(gpio::GPIOA, 10, true); // pull-up on RX
    gpio::configure(gpio::GPIOA, 10, gpio::Mode::InputPull);
    (void)g_console.configure(g_tree.apb2_hz, kConsoleBaud);
}

void exit(int /*code*/) {
    detail::g_console.flush();
    for (;;) {
        __asm volatile("wfi");
    }
}

} // namespace board
