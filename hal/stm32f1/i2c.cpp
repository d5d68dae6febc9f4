#include "hal/stm32f1/i2c.hpp"

#include "hal/stm32f1/gpio.hpp"
#include "hal/stm32f1/rcc.hpp"

namespace hal::stm32f1 {

void I2c1PinControl::enable_clocks() {
    mmio::modify(RCC_APB2ENR, 0, RCC_APB2ENR_IOPBEN | RCC_APB2ENR_AFIOEN);
    mmio::modify(RCC_APB1ENR, 0, RCC_APB1ENR_I2C1EN);
    const std::uint32_t settled = mmio::reg32(RCC_APB1ENR); // the enable lands before first use
    (void)settled;
}

void I2c1PinControl::reset_peripheral() {
    mmio::modify(RCC_APB1RSTR, 0, RCC_APB1RSTR_I2C1RST);
    mmio::modify(RCC_APB1RSTR, RCC_APB1RSTR_I2C1RST, 0);
}

void I2c1PinControl::to_i2c() {
    gpio::configure(gpio::GPIOB, I2C1_SCL_PIN, gpio::Mode::AlternateOpenDrain);
    gpio::configure(gpio::GPIOB, I2C1_SDA_PIN, gpio::Mode::AlternateOpenDrain);
}

void I2c1PinControl::to_gpio() {
    gpio::write(gpio::GPIOB, I2C1_SCL_PIN, true); // released before switching to output
    gpio::write(gpio::GPIOB, I2C1_SDA_PIN, true);
    gpio::configure(gpio::GPIOB, I2C1_SCL_PIN, gpio::Mode::OutputOpenDrain);
    gpio::configure(gpio::GPIOB, I2C1_SDA_PIN, gpio::Mode::OutputOpenDrain);
}

void I2c1PinControl::scl(bool high) {
    gpio::write(gpio::GPIOB, I2C1_SCL_PIN, high);
}
void I2c1PinControl::sda(bool high) {
    gpio::write(gpio::GPIOB, I2C1_SDA_PIN, high);
}
bool I2c1PinControl::scl_is_high() const {
    return gpio::read(gpio::GPIOB, I2C1_SCL_PIN);
}
bool I2c1PinControl::sda_is_high() const {
    return gpio::read(gpio::GPIOB, I2C1_SDA_PIN);
}

I2c1::I2c1(cortex_m::SysTickClock& clock, std::uint32_t pclk1_hz, std::uint32_t bus_hz)
    : master_{I2C1_BASE, pins_, clock, stm32::i2c_v1::MasterConfig{pclk1_hz, bus_hz, 36, 0}} {}

I2cStatus I2c1::init() {
    return master_.init();
}

I2cStatus I2c1::write(std::uint8_t address, const std::uint8_t* tx, std::size_t n) {
    return master_.write(address, tx, n);
}

I2cStatus I2c1::write_read(std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                           std::uint8_t* rx, std::size_t nrx) {
    return master_.write_read(address, tx, ntx, rx, nrx);
}

I2cStatus I2c1::recover() {
    return master_.recover();
}

} // namespace hal::stm32f1
