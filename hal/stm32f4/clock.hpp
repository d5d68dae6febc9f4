#pragma once
// STM32F411 clock tree from HSE through the main PLL, register level (RM0383 §6). Every ready-bit
// wait is bounded; on any failure the chip is put back on the 16 MHz HSI and the fault returned.
#include <cstdint>

#include "hal/stm32/clock_result.hpp"
#include "hal/stm32f4/clock_config.hpp"

namespace hal::stm32f4 {

inline constexpr std::uint32_t kHsiHz = 16'000'000;

/// Brings up SYSCLK = PLL(HSE); AHB /1, APB1 /2 (<= 50 MHz), APB2 /1.
stm32::ClockTree configure_clock_tree(std::uint32_t hse_hz, PllConfig pll);

} // namespace hal::stm32f4
