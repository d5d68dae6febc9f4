#pragma once
// STM32F411 RCC, PWR and FLASH interface registers used here (RM0383 §6.3, §5.4, §3.8).
#include <cstdint>

namespace hal::stm32f4 {

inline constexpr std::uintptr_t RCC_BASE = 0x40023800;
inline constexpr std::uintptr_t RCC_CR = RCC_BASE + 0x00;
inline constexpr std::uintptr_t RCC_PLLCFGR = RCC_BASE + 0x04;
inline constexpr std::uintptr_t RCC_CFGR = RCC_BASE + 0x08;
inline constexpr std::uintptr_t RCC_AHB1ENR = RCC_BASE + 0x30;
inline constexpr std::uintptr_t RCC_APB1ENR = RCC_BASE + 0x40;
inline constexpr std::uintptr_t RCC_APB2ENR = RCC_BASE + 0x44;
inline constexpr std::uintptr_t RCC_APB1RSTR = RCC_BASE + 0x20;

inline constexpr std::uint32_t RCC_CR_HSION = 1U << 0;
inline constexpr std::uint32_t RCC_CR_HSIRDY = 1U << 1;
inline constexpr std::uint32_t RCC_CR_HSEON = 1U << 16;
inline constexpr std::uint32_t RCC_CR_HSERDY = 1U << 17;
inline constexpr std::uint32_t RCC_CR_PLLON = 1U << 24;
inline constexpr std::uint32_t RCC_CR_PLLRDY = 1U << 25;

inline constexpr std::uint32_t RCC_CFGR_SW_MASK = 0x3U;
inline constexpr std::uint32_t RCC_CFGR_SW_HSI = 0x0U;
inline constexpr std::uint32_t RCC_CFGR_SW_PLL = 0x2U;
inline constexpr std::uint32_t RCC_CFGR_SWS_MASK = 0x3U << 2;
inline constexpr std::uint32_t RCC_CFGR_SWS_HSI = 0x0U << 2;
inline constexpr std::uint32_t RCC_CFGR_SWS_PLL = 0x2U << 2;
inline constexpr std::uint32_t RCC_CFGR_HPRE_MASK = 0xFU << 4;
inline constexpr std::uint32_t RCC_CFGR_HPRE_DIV1 = 0x0U << 4;
inline constexpr std::uint32_t RCC_CFGR_PPRE1_MASK = 0x7U << 10;
inline constexpr std::uint32_t RCC_CFGR_PPRE1_DIV2 = 0x4U << 10;
inline constexpr std::uint32_t RCC_CFGR_PPRE2_MASK = 0x7U << 13;
inline constexpr std::uint32_t RCC_CFGR_PPRE2_DIV1 = 0x0U << 13;

inline constexpr std::uint32_t RCC_AHB1ENR_GPIOAEN = 1U << 0;
inline constexpr std::uint32_t RCC_AHB1ENR_GPIOBEN = 1U << 1;
inline constexpr std::uint32_t RCC_APB1ENR_I2C1EN = 1U << 21;
inline constexpr std::uint32_t RCC_APB1ENR_PWREN = 1U << 28;
inline constexpr std::uint32_t RCC_APB1RSTR_I2C1RST = 1U << 21;
inline constexpr std::uint32_t RCC_APB2ENR_USART1EN = 1U << 4;

inline constexpr std::uintptr_t PWR_CR = 0x40007000;
inline constexpr std::uintptr_t PWR_CSR = 0x40007004;
inline constexpr std::uint32_t PWR_CR_VOS_MASK = 0x3U << 14;
inline constexpr std::uint32_t PWR_CR_VOS_SCALE1 = 0x3U << 14;
inline constexpr std::uint32_t PWR_CSR_VOSRDY = 1U << 14;

inline constexpr std::uintptr_t FLASH_ACR = 0x40023C00;
inline constexpr std::uint32_t FLASH_ACR_PRFTEN = 1U << 8;
inline constexpr std::uint32_t FLASH_ACR_ICEN = 1U << 9;
inline constexpr std::uint32_t FLASH_ACR_DCEN = 1U << 10;

} // namespace hal::stm32f4
