#include "hal/stm32f4/clock.hpp"

#include "hal/cortex_m/mmio.hpp"
#include "hal/stm32/ready_wait.hpp"
#include "hal/stm32f4/rcc.hpp"

namespace hal::stm32f4 {
namespace {
using mmio::reg32;
using stm32::ClockFault;
using stm32::ClockSource;
using stm32::ClockTree;

ClockTree fall_back_to_hsi(ClockFault fault) {
    // Select HSI, then stop the PLL and HSE. Bus prescalers /1: 16 MHz is within every limit.
    reg32(RCC_CR) |= RCC_CR_HSION;
    (void)stm32::wait_bits(RCC_CR, RCC_CR_HSIRDY, RCC_CR_HSIRDY);
    mmio::modify(RCC_CFGR,
                 RCC_CFGR_SW_MASK | RCC_CFGR_PPRE1_MASK | RCC_CFGR_PPRE2_MASK | RCC_CFGR_HPRE_MASK,
                 RCC_CFGR_SW_HSI);
    (void)stm32::wait_bits(RCC_CFGR, RCC_CFGR_SWS_MASK, RCC_CFGR_SWS_HSI);
    reg32(RCC_CR) &= ~(RCC_CR_PLLON | RCC_CR_HSEON);
    return ClockTree{ClockSource::Hsi, fault, kHsiHz, kHsiHz, kHsiHz};
}
} // namespace

stm32::ClockTree configure_clock_tree(std::uint32_t hse_hz, PllConfig pll) {
    const std::uint32_t sysclk = pll_sysclk_hz(hse_hz, pll);

    // Voltage scale 1 allows HCLK up to 100 MHz (RM0383 §5.1.3).
    reg32(RCC_APB1ENR) |= RCC_APB1ENR_PWREN;
    (void)mmio::read(RCC_APB1ENR); // the enable takes effect before the next access
    mmio::modify(PWR_CR, PWR_CR_VOS_MASK, PWR_CR_VOS_SCALE1);

    reg32(RCC_CR) |= RCC_CR_HSEON;
    if (!stm32::wait_bits(RCC_CR, RCC_CR_HSERDY, RCC_CR_HSERDY)) {
        return fall_back_to_hsi(ClockFault::HseTimeout);
    }

    reg32(RCC_PLLCFGR) = pllcfgr_value(pll);
    // Wait states before the clock goes up (RM0383 §3.4.1), with prefetch and caches.
    reg32(FLASH_ACR) = flash_latency(sysclk) | FLASH_ACR_PRFTEN | FLASH_ACR_ICEN | FLASH_ACR_DCEN;
    mmio::modify(RCC_CFGR, RCC_CFGR_HPRE_MASK | RCC_CFGR_PPRE1_MASK | RCC_CFGR_PPRE2_MASK,
                 RCC_CFGR_HPRE_DIV1 | RCC_CFGR_PPRE1_DIV2 | RCC_CFGR_PPRE2_DIV1);

    reg32(RCC_CR) |= RCC_CR_PLLON;
    if (!stm32::wait_bits(RCC_CR, RCC_CR_PLLRDY, RCC_CR_PLLRDY)) {
        return fall_back_to_hsi(ClockFault::PllTimeout);
    }
    if (!stm32::wait_bits(PWR_CSR, PWR_CSR_VOSRDY, PWR_CSR_VOSRDY)) {
        return fall_back_to_hsi(ClockFault::VosTimeout);
    }

    mmio::modify(RCC_CFGR, RCC_CFGR_SW_MASK, RCC_CFGR_SW_PLL);
    if (!stm32::wait_bits(RCC_CFGR, RCC_CFGR_SWS_MASK, RCC_CFGR_SWS_PLL)) {
        return fall_back_to_hsi(ClockFault::SwitchTimeout);
    }
    return ClockTree{ClockSource::HsePll, ClockFault::None, sysclk, sysclk / 2U, sysclk};
}

} // namespace hal::stm32f4
