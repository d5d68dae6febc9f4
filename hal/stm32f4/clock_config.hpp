#pragma once
// STM32F411 PLL arithmetic (RM0383 §6.3.2 RCC_PLLCFGR), pure so the host tests check it.
#include <cstdint>

namespace hal::stm32f4 {

struct PllConfig {
    std::uint32_t m; ///< input divider, 2..63: VCO input = f_in / m, must be 1..2 MHz
    std::uint32_t n; ///< VCO multiplier, 50..432: VCO output 100..432 MHz
    std::uint32_t p; ///< 2, 4, 6 or 8: SYSCLK = VCO / p, at most 100 MHz on the F411
    std::uint32_t q; ///< 2..15: USB/SDIO clock = VCO / q
};

constexpr std::uint32_t pll_vco_in_hz(std::uint32_t f_in_hz, PllConfig c) {
    return f_in_hz / c.m;
}
constexpr std::uint32_t pll_vco_out_hz(std::uint32_t f_in_hz, PllConfig c) {
    return pll_vco_in_hz(f_in_hz, c) * c.n;
}
constexpr std::uint32_t pll_sysclk_hz(std::uint32_t f_in_hz, PllConfig c) {
    return pll_vco_out_hz(f_in_hz, c) / c.p;
}

/// Every limit of RM0383 §6.3.2 and DS10314 Table 16 (F411: f_HCLK <= 100 MHz).
constexpr bool pll_valid(std::uint32_t f_in_hz, PllConfig c) {
    const bool fields = c.m >= 2 && c.m <= 63 && c.n >= 50 && c.n <= 432 &&
                        (c.p == 2 || c.p == 4 || c.p == 6 || c.p == 8) && c.q >= 2 && c.q <= 15;
    if (!fields || f_in_hz % c.m != 0) {
        return false;
    }
    const std::uint32_t vin = pll_vco_in_hz(f_in_hz, c);
    const std::uint32_t vout = pll_vco_out_hz(f_in_hz, c);
    return vin >= 1'000'000 && vin <= 2'000'000 && vout >= 100'000'000 && vout <= 432'000'000 &&
           pll_sysclk_hz(f_in_hz, c) <= 100'000'000;
}

/// PLLCFGR value: PLLM[5:0], PLLN[14:6], PLLP[17:16] = p/2 - 1, PLLSRC[22] = HSE, PLLQ[27:24].
constexpr std::uint32_t pllcfgr_value(PllConfig c) {
    return c.m | (c.n << 6) | (((c.p / 2U) - 1U) << 16) | (1U << 22) | (c.q << 24);
}

/// Flash wait states for HCLK at 2.7..3.6 V (RM0383 Table 5): one per 30 MHz.
constexpr std::uint32_t flash_latency(std::uint32_t hclk_hz) {
    return hclk_hz == 0 ? 0U : (hclk_hz - 1U) / 30'000'000U;
}

/// Black Pill: 25 MHz crystal -> 1 MHz VCO input -> 200 MHz VCO -> 100 MHz SYSCLK.
inline constexpr std::uint32_t kBlackPillHseHz = 25'000'000;
inline constexpr PllConfig kBlackPillPll{25, 200, 2, 4};
static_assert(pll_valid(kBlackPillHseHz, kBlackPillPll));
static_assert(pll_sysclk_hz(kBlackPillHseHz, kBlackPillPll) == 100'000'000);

} // namespace hal::stm32f4
