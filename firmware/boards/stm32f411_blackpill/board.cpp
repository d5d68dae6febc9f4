// WeAct Black Pill (STM32F411CEU6): HSE 25 MHz -> 100 MHz, console on USART1 PA9 (TX) /
// PA10 (RX), AF7 (DS10314 Table 9).
#include "firmware/boards/common/board_state.hpp"
#include "firmware/boards/common/vector_table.hpp"
#include "hal/cortex_m/mmio.hpp"
#include "hal/stm32f4/clock.hpp"
#include "hal/stm32f4/gpio.hpp"
#include "hal/stm32f4/rcc.hpp"

namespace board {
namespace {
constexpr std::uintptr_t USART1_BASE = 0x40011000;
} // namespace

namespace detail {
const Identity kIdentity{"stm32f411-blackpill", "STM32F411CE", "Cortex-M4F", false};

hal::stm32::Usart g_console{USART1_BASE};
hal::cortex_m::SysTickClock g_clock;
hal::stm32::ClockTree g_tree{hal::stm32::ClockSource::Hsi, hal::stm32::ClockFault::None,
                             hal::stm32f4::kHsiHz, hal::stm32f4::kHsiHz, hal::stm32f4::kHsiHz};
} // namespace detail

// The system vectors only: no device interrupt is enabled (vector_table.hpp).
__attribute__((section(".isr_vector"), used)) const SystemOnlyVectorTable g_vectors =
    kSystemVectors;

void init() {
    using namespace detail;
    using namespace hal::stm32f4;
    g_tree = configure_clock_tree(kBlackPillHseHz, kBlackPillPll);
    (void)g_clock.start(g_tree.sysclk_hz);

    hal::mmio::reg32(RCC_AHB1ENR) |= RCC_AHB1ENR_GPIOAEN;
    hal::mmio::reg32(RCC_APB2ENR) |= RCC_APB2ENR_USART1EN;
    (void)hal::mmio::read(RCC_APB2ENR);
    gpio::configure(gpio::GPIOA, 9,
                    {gpio::Mode::Alternate, gpio::OutputType::PushPull, gpio::Pull::None,
                     gpio::Speed::High, 7});
    gpio::configure(
        gpio::GPIOA, 10,
        {gpio::Mode::Alternate, gpio::OutputType::PushPull, gpio::Pull::Up, gpio::Speed::High, 7});
    (void)g_console.configure(g_tree.apb2_hz, kConsoleBaud);
}

void exit(int /*code*/) {
    detail::g_console.flush();
    for (;;) {
        __asm volatile("wfi");
    }
}

} // namespace board
