#pragma once
// I2C1 master of the STM32F103 "Blue Pill" (RM0008 §26; I2C1 at 0x40005400, SCL PB6, SDA PB7,
// alternate function open drain, no remap), 100 or 400 kHz, polled, every wait bounded, with the
// reference manual's 1- and 2-byte read sequences for the F1 errata (ES096 §2.13). Implements
// hal/i2c.hpp; the event sequences live in hal/stm32/i2c_v1.hpp.
#include <cstddef>
#include <cstdint>

#include "hal/cortex_m/systick.hpp"
#include "hal/i2c.hpp"
#include "hal/stm32/i2c_v1.hpp"

namespace hal::stm32f1 {

inline constexpr std::uintptr_t I2C1_BASE = 0x40005400;
inline constexpr std::uint32_t I2C1_SCL_PIN = 6; // PB6
inline constexpr std::uint32_t I2C1_SDA_PIN = 7; // PB7

/// Pin and clock policy for the shared master (see i2c_v1.hpp).
class I2c1PinControl {
  public:
    void enable_clocks();
    void reset_peripheral();
    void to_i2c();
    void to_gpio();
    void scl(bool high);
    void sda(bool high);
    [[nodiscard]] bool scl_is_high() const;
    [[nodiscard]] bool sda_is_high() const;
};

class I2c1 {
  public:
    /// `pclk1_hz`: the APB1 clock (36 MHz at 72 MHz SYSCLK); `bus_hz`: 100'000 or 400'000.
    I2c1(cortex_m::SysTickClock& clock, std::uint32_t pclk1_hz, std::uint32_t bus_hz);

    /// Clocks, pins, timing; recovers a stuck bus first. BusBusy if it stays stuck.
    I2cStatus init();
    I2cStatus write(std::uint8_t address, const std::uint8_t* tx, std::size_t n);
    I2cStatus write_read(std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                         std::uint8_t* rx, std::size_t nrx);
    I2cStatus recover();
    [[nodiscard]] const stm32::i2c_v1::Timing& timing() const { return master_.timing(); }

  private:
    I2c1PinControl pins_;
    stm32::i2c_v1::Master<I2c1PinControl, cortex_m::SysTickClock> master_;
};

static_assert(is_i2c_bus_v<I2c1>);

} // namespace hal::stm32f1
