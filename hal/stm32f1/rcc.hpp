#pragma once
// STM32F103 RCC and FLASH interface registers used here (RM0008 §7.3, §3.3.3).
#include <cstdint>

namespace hal::stm32f1 {

inline constexpr std::uintptr_t RCC_BASE = 0x40021000;
inline constexpr std::uintptr_t RCC_CR = RCC_BASE + 0x00;
inline constexpr std::uintptr_t RCC_CFGR = RCC_BASE + 0x04;
inline constexpr std::uintptr_t RCC_APB1RSTR = RCC_BASE + 0x10;
inline constexpr std::uintptr_t RCC_APB2ENR = RCC_BASE + 0x18;
inline constexpr std::uintptr_t RCC_APB1ENR = RCC_BASE + 0x1C;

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
inline constexpr std::uint32_t RCC_CFGR_PPRE1_MASK = 0x7U << 8;
inline constexpr std::uint32_t RCC_CFGR_PPRE1_DIV2 = 0x4U << 8;
inline constexpr std::uint32_t RCC_CFGR_PPRE2_MASK = 0x7U << 11;
inline constexpr std::uint32_t RCC_CFGR_ADCPRE_MASK = 0x3U << 14;
inline constexpr std::uint32_t RCC_CFGR_ADCPRE_DIV6 = 0x2U << 14;
inline constexpr std::uint32_t RCC_CFGR_PLLSRC_HSE = 1U << 16;
inline constexpr std::uint32_t RCC_CFGR_PLLXTPRE = 1U << 17;
inline constexpr std::uint32_t RCC_CFGR_PLLMUL_MASK = 0xFU << 18;
inline constexpr std::uint32_t RCC_CFGR_USBPRE = 1U << 22;

inline constexpr std::uint32_t RCC_APB2ENR_AFIOEN = 1U << 0;
inline constexpr std::uint32_t RCC_APB2ENR_IOPAEN = 1U << 2;
inline constexpr std::uint32_t RCC_APB2ENR_IOPBEN = 1U << 3;
inline constexpr std::uint32_t RCC_APB2ENR_USART1EN = 1U << 14;
inline constexpr std::uint32_t RCC_APB1ENR_I2C1EN = 1U << 21;
inline constexpr std::uint32_t RCC_APB1RSTR_I2C1RST = 1U << 21;

inline constexpr std::uintptr_t FLASH_ACR = 0x40022000;
inline constexpr std::uint32_t FLASH_ACR_PRFTBE = 1U << 4;

/// PLLMUL field for a multiplier of 2..16 (RM0008 §7.3.2: 0000 = x2 ... 1110 = x16).
constexpr std::uint32_t pllmul_field(std::uint32_t multiplier) {
    return ((multiplier - 2U) & 0xFU) << 18;
}

/// Flash wait states (RM0008 §3.3.3): 0 up to 24 MHz, 1 up to 48 MHz, 2 up to 72 MHz.
constexpr std::uint32_t flash_latency(std::uint32_t sysclk_hz) {
    return sysclk_hz <= 24'000'000 ? 0U : (sysclk_hz <= 48'000'000 ? 1U : 2U);
}

} // namespace hal::stm32f1
