#pragma once
// STM32F103 clock tree from HSE through the PLL, register level (RM0008 §7). Every ready-bit wait
// is bounded; on any failure the chip is put back on the 8 MHz HSI and the fault returned.
#include <cstdint>

#include "hal/stm32/clock_result.hpp"

namespace hal::stm32f1 {

inline constexpr std::uint32_t kHsiHz = 8'000'000;
inline constexpr std::uint32_t kBluePillHseHz = 8'000'000;
inline constexpr std::uint32_t kBluePillPllMul = 9; ///< 8 MHz x 9 = 72 MHz, the F103 maximum

/// SYSCLK = HSE x multiplier (at most 72 MHz); AHB /1, APB1 /2 (<= 36 MHz), APB2 /1, ADC /6.
stm32::ClockTree configure_clock_tree(std::uint32_t hse_hz, std::uint32_t pll_multiplier);

} // namespace hal::stm32f1
