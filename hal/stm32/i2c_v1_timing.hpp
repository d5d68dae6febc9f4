#pragma once
// Timing registers of the STM32 "I2C v1" peripheral (F1, F2, F4, L1), pure and host-tested.
// RM0008 rev 21 §26.6.2 (CR2.FREQ = PCLK1 in MHz), §26.6.8 (CCR), §26.6.9 (TRISE);
// RM0383 rev 3 §18.6.2/8/9 give the same formulas for the F411.
//   standard mode (<= 100 kHz): T_high = T_low = CCR * T_pclk          -> f = PCLK1 / (2 CCR)
//   fast mode (<= 400 kHz, DUTY 0): T_high = CCR T_pclk, T_low = 2 CCR T_pclk -> f = PCLK1 / (3
//   CCR) TRISE = max rise time / T_pclk + 1: 1000 ns standard, 300 ns fast.
// CCR is rounded up so the bus never runs faster than requested.
#include <cstdint>

namespace hal::stm32::i2c_v1 {

struct Timing {
    bool ok = false;            ///< false when PCLK1 or the bus rate cannot be programmed
    bool fast = false;          ///< CCR.F/S
    std::uint32_t freq_mhz = 0; ///< CR2.FREQ
    std::uint32_t ccr = 0;      ///< CCR[11:0]
    std::uint32_t trise = 0;    ///< TRISE[5:0]
    std::uint32_t actual_hz = 0;
};

/// `max_freq_mhz`: 36 on the F103 (APB1 limit), 50 on the F411.
constexpr Timing compute_timing(std::uint32_t pclk1_hz, std::uint32_t bus_hz,
                                std::uint32_t max_freq_mhz) {
    Timing t;
    t.freq_mhz = pclk1_hz / 1'000'000u;
    if (bus_hz == 0 || bus_hz > 400'000u || t.freq_mhz < 2 || t.freq_mhz > max_freq_mhz) {
        return t;
    }
    t.fast = bus_hz > 100'000u;
    if (!t.fast) {
        t.ccr = (pclk1_hz + 2u * bus_hz - 1u) / (2u * bus_hz);
        t.ccr = t.ccr < 4u ? 4u : t.ccr; // minimum in standard mode
        t.trise = t.freq_mhz + 1u;
        t.actual_hz = pclk1_hz / (2u * t.ccr);
    } else {
        if (t.freq_mhz < 4) {
            return t; // fast mode needs PCLK1 >= 4 MHz
        }
        t.ccr = (pclk1_hz + 3u * bus_hz - 1u) / (3u * bus_hz);
        t.ccr = t.ccr < 1u ? 1u : t.ccr;
        t.trise = t.freq_mhz * 300u / 1000u + 1u;
        t.actual_hz = pclk1_hz / (3u * t.ccr);
    }
    t.ok = t.ccr <= 0xFFFu && t.trise <= 0x3Fu;
    return t;
}

/// Microseconds one byte (9 bit times) takes on the bus at the programmed rate, for timeouts.
constexpr std::uint32_t byte_time_us(const Timing& t) {
    return t.actual_hz == 0 ? 1000u : (9u * 1'000'000u + t.actual_hz - 1u) / t.actual_hz;
}

} // namespace hal::stm32::i2c_v1
