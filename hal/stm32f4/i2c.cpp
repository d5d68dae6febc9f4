#include "hal/stm32f4/i2c.hpp"

#include "hal/stm32f4/gpio.hpp"
#include "hal/stm32f4/rcc.hpp"

namespace hal::stm32f4 {

namespace {
constexpr std::uint32_t AF4_I2C1 = 4;
} // namespace

template <I2c1Pins P> void I2c1PinControl<P>::enable_clocks() {
    mmio::modify(RCC_AHB1ENR, 0, RCC_AHB1ENR_GPIOBEN);
    mmio::modify(RCC_APB1ENR, 0, RCC_APB1ENR_I2C1EN);
    const std::uint32_t settled = mmio::reg32(RCC_APB1ENR); // the enable lands before first use
    (void)settled;
}

template <I2c1Pins P> void I2c1PinControl<P>::reset_peripheral() {
    mmio::modify(RCC_APB1RSTR, 0, RCC_APB1RSTR_I2C1RST);
    mmio::modify(RCC_APB1RSTR, RCC_APB1RSTR_I2C1RST, 0);
}

template <I2c1Pins P> void I2c1PinControl<P>::to_i2c() {
    const gpio::PinConfig c{gpio::Mode::Alternate, gpio::OutputType::OpenDrain, gpio::Pull::Up,
                            gpio::Speed::High, AF4_I2C1};
    gpio::configure(gpio::GPIOB, kScl, c);
    gpio::configure(gpio::GPIOB, kSda, c);
}

template <I2c1Pins P> void I2c1PinControl<P>::to_gpio() {
    gpio::write(gpio::GPIOB, kScl, true); // released (open drain, pulled up) before output
    gpio::write(gpio::GPIOB, kSda, true);
    const gpio::PinConfig c{gpio::Mode::Output, gpio::OutputType::OpenDrain, gpio::Pull::Up,
                            gpio::Speed::High, 0};
    gpio::configure(gpio::GPIOB, kScl, c);
    gpio::configure(gpio::GPIOB, kSda, c);
}

template <I2c1Pins P> void I2c1PinControl<P>::scl(bool high) {
    gpio::write(gpio::GPIOB, kScl, high);
}
template <I2c1Pins P> void I2c1PinControl<P>::sda(bool high) {
    gpio::write(gpio::GPIOB, kSda, high);
}
template <I2c1Pins P> bool I2c1PinControl<P>::scl_is_high() const {
    return gpio::read(gpio::GPIOB, kScl);
}
template <I2c1Pins P> bool I2c1PinControl<P>::sda_is_high() const {
    return gpio::read(gpio::GPIOB, kSda);
}

template <I2c1Pins P>
I2c1Bus<P>::I2c1Bus(cortex_m::SysTickClock& clock, std::uint32_t pclk1_hz, std::uint32_t bus_hz)
    : master_{I2C1_BASE, pins_, clock, stm32::i2c_v1::MasterConfig{pclk1_hz, bus_hz, 50, 0}} {}

template <I2c1Pins P> I2cStatus I2c1Bus<P>::init() {
    return master_.init();
}

template <I2c1Pins P>
I2cStatus I2c1Bus<P>::write(std::uint8_t address, const std::uint8_t* tx, std::size_t n) {
    return master_.write(address, tx, n);
}

template <I2c1Pins P>
I2cStatus I2c1Bus<P>::write_read(std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                                 std::uint8_t* rx, std::size_t nrx) {
    return master_.write_read(address, tx, ntx, rx, nrx);
}

template <I2c1Pins P> I2cStatus I2c1Bus<P>::recover() {
    return master_.recover();
}

template class I2c1PinControl<I2c1Pins::PB6_PB7>;
template class I2c1PinControl<I2c1Pins::PB8_PB9>;
template class I2c1Bus<I2c1Pins::PB6_PB7>;
template class I2c1Bus<I2c1Pins::PB8_PB9>;

} // namespace hal::stm32f4
