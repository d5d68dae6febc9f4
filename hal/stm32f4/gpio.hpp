#pragma once
// STM32F4 GPIO port registers (RM0383 §8.4): 2-bit MODER/OSPEEDR/PUPDR fields, 4-bit AFR fields.
#include <cstdint>

#include "hal/cortex_m/mmio.hpp"

namespace hal::stm32f4::gpio {

inline constexpr std::uintptr_t GPIOA = 0x40020000;
inline constexpr std::uintptr_t GPIOB = 0x40020400;
inline constexpr std::uintptr_t MODER = 0x00;
inline constexpr std::uintptr_t OTYPER = 0x04;
inline constexpr std::uintptr_t OSPEEDR = 0x08;
inline constexpr std::uintptr_t PUPDR = 0x0C;
inline constexpr std::uintptr_t IDR = 0x10;
inline constexpr std::uintptr_t BSRR = 0x18;
inline constexpr std::uintptr_t AFRL = 0x20;
inline constexpr std::uintptr_t AFRH = 0x24;

enum class Mode : std::uint32_t { Input = 0, Output = 1, Alternate = 2, Analog = 3 };
enum class OutputType : std::uint32_t { PushPull = 0, OpenDrain = 1 };
enum class Pull : std::uint32_t { None = 0, Up = 1, Down = 2 };
enum class Speed : std::uint32_t { Low = 0, Medium = 1, Fast = 2, High = 3 };

struct PinConfig {
    Mode mode;
    OutputType type = OutputType::PushPull;
    Pull pull = Pull::None;
    Speed speed = Speed::Low;
    std::uint32_t alternate = 0; ///< AF0..AF15, with Mode::Alternate
};

inline void configure(std::uintptr_t port, std::uint32_t pin, PinConfig c) {
    pin &= 15U; // pins 0..15: every shift below stays defined for any argument
    const std::uint32_t two = pin * 2U;
    // Alternate function number first, so the pin never drives a wrong function.
    const std::uintptr_t afr = pin < 8U ? AFRL : AFRH;
    const std::uint32_t four = (pin % 8U) * 4U;
    mmio::modify(port + afr, 0xFU << four, (c.alternate & 0xFU) << four);
    mmio::modify(port + OTYPER, 1U << pin, static_cast<std::uint32_t>(c.type) << pin);
    mmio::modify(port + OSPEEDR, 3U << two, static_cast<std::uint32_t>(c.speed) << two);
    mmio::modify(port + PUPDR, 3U << two, static_cast<std::uint32_t>(c.pull) << two);
    mmio::modify(port + MODER, 3U << two, static_cast<std::uint32_t>(c.mode) << two);
}

inline void write(std::uintptr_t port, std::uint32_t pin, bool high) {
    pin &= 15U; // pins 0..15: the shift stays defined for any argument
    mmio::reg32(port + BSRR) = high ? (1U << pin) : (1U << (pin + 16U));
}

[[nodiscard]] inline bool read(std::uintptr_t port, std::uint32_t pin) {
    return ((mmio::reg32(port + IDR) >> pin) & 1U) != 0U;
}

} // namespace hal::stm32f4::gpio
