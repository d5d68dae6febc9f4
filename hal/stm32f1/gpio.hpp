#pragma once
// STM32F1 GPIO port registers (RM0008 §9.2): one 4-bit CNF[1:0]MODE[1:0] field per pin in
// CRL (pins 0-7) / CRH (pins 8-15).
#include <cstdint>

#include "hal/cortex_m/mmio.hpp"

namespace hal::stm32f1::gpio {

inline constexpr std::uintptr_t GPIOA = 0x40010800;
inline constexpr std::uintptr_t GPIOB = 0x40010C00;
inline constexpr std::uintptr_t CRL = 0x00;
inline constexpr std::uintptr_t CRH = 0x04;
inline constexpr std::uintptr_t IDR = 0x08;
inline constexpr std::uintptr_t ODR = 0x0C;
inline constexpr std::uintptr_t BSRR = 0x10;

/// The 4-bit field value: CNF << 2 | MODE (MODE 11 = output 50 MHz).
enum class Mode : std::uint32_t {
    Analog = 0x0,
    InputFloating = 0x4,
    InputPull = 0x8, ///< pull-up or pull-down chosen by ODR
    OutputPushPull = 0x3,
    OutputOpenDrain = 0x7,
    AlternatePushPull = 0xB,
    AlternateOpenDrain = 0xF,
};

inline void configure(std::uintptr_t port, std::uint32_t pin, Mode mode) {
    const std::uintptr_t cr = pin < 8U ? CRL : CRH;
    const std::uint32_t shift = (pin % 8U) * 4U;
    mmio::modify(port + cr, 0xFU << shift, static_cast<std::uint32_t>(mode) << shift);
}

inline void write(std::uintptr_t port, std::uint32_t pin, bool high) {
    mmio::reg32(port + BSRR) = high ? (1U << pin) : (1U << (pin + 16U));
}

[[nodiscard]] inline bool read(std::uintptr_t port, std::uint32_t pin) {
    return ((mmio::reg32(port + IDR) >> pin) & 1U) != 0U;
}

} // namespace hal::stm32f1::gpio
