#include "hal/stm32f1/clock.hpp"

#include "hal/cortex_m/mmio.hpp"
#include "hal/stm32/ready_wait.hpp"
#include "hal/stm32f1/rcc.hpp"

namespace hal::stm32f1 {
namespace {
using mmio::reg32;
using stm32::ClockFault;
using stm32::ClockSource;
using stm32::ClockTree;

ClockTree fall_back_to_hsi(ClockFault fault) {
    reg32(RCC_CR) |= RCC_CR_HSION;
    (void)stm32::wait_bits(RCC_CR, RCC_CR_HSIRDY, RCC_CR_HSIRDY);
    mmio::modify(RCC_CFGR,
                 RCC_CFGR_SW_MASK | RCC_CFGR_HPRE_MASK | RCC_CFGR_PPRE1_MASK | RCC_CFGR_PPRE2_MASK,
                 RCC_CFGR_SW_HSI);
    (void)stm32::wait_bits(RCC_CFGR, RCC_CFGR_SWS_MASK, RCC_CFGR_SWS_HSI);
    reg32(RCC_CR) &= ~(RCC_CR_PLLON | RCC_CR_HSEON);
    return ClockTree{ClockSource::Hsi, fault, kHsiHz, kHsiHz, kHsiHz};
}
} // namespace

stm32::ClockTree configure_clock_tree(std::uint32_t hse_hz, std::uint32_t pll_multiplier) {
    const std::uint32_t sysclk = hse_hz * pll_multiplier;

    reg32(RCC_CR) |= RCC_CR_HSEON;
    if (!stm32::wait_bits(RCC_CR, RCC_CR_HSERDY, RCC_CR_HSERDY)) {
        return fall_back_to_hsi(ClockFault::HseTimeout);
    }
    // Wait states and prefetch before the clock goes up.
    reg32(FLASH_ACR) = flash_latency(sysclk) | FLASH_ACR_PRFTBE;
    // PLL from HSE undivided; USB /1.5 (48 MHz at 72 MHz); APB1 /2; ADC /6.
    mmio::modify(RCC_CFGR,
                 RCC_CFGR_HPRE_MASK | RCC_CFGR_PPRE1_MASK | RCC_CFGR_PPRE2_MASK |
                     RCC_CFGR_ADCPRE_MASK | RCC_CFGR_PLLSRC_HSE | RCC_CFGR_PLLXTPRE |
                     RCC_CFGR_PLLMUL_MASK | RCC_CFGR_USBPRE,
                 RCC_CFGR_PPRE1_DIV2 | RCC_CFGR_ADCPRE_DIV6 | RCC_CFGR_PLLSRC_HSE |
                     pllmul_field(pll_multiplier));

    reg32(RCC_CR) |= RCC_CR_PLLON;
    if (!stm32::wait_bits(RCC_CR, RCC_CR_PLLRDY, RCC_CR_PLLRDY)) {
        return fall_back_to_hsi(ClockFault::PllTimeout);
    }
    mmio::modify(RCC_CFGR, RCC_CFGR_SW_MASK, RCC_CFGR_SW_PLL);
    if (!stm32::wait_bits(RCC_CFGR, RCC_CFGR_SWS_MASK, RCC_CFGR_SWS_PLL)) {
        return fall_back_to_hsi(ClockFault::SwitchTimeout);
    }
    return ClockTree{ClockSource::HsePll, ClockFault::None, sysclk, sysclk / 2U, sysclk};
}

} // namespace hal::stm32f1
