#pragma once
// Pure arithmetic of the SysTick microsecond time base, separate from the registers so the host
// tests can check it.
#include <cstdint>

namespace hal::cortex_m {

/// SysTick RELOAD for a 1 kHz tick: the counter counts RELOAD..0, so the period is RELOAD + 1
/// core clocks (ARM DDI 0403E B3.3.1). The reload field is 24 bits wide.
constexpr std::uint32_t systick_reload_1khz(std::uint32_t core_clock_hz) {
    return core_clock_hz / 1000U - 1U;
}

constexpr bool systick_reload_fits(std::uint32_t core_clock_hz) {
    return core_clock_hz >= 1000U && systick_reload_1khz(core_clock_hz) <= 0x00FFFFFFU;
}

/// Microseconds from a millisecond count and the current down-counter value.
constexpr std::uint64_t systick_micros(std::uint64_t milliseconds, std::uint32_t value,
                                       std::uint32_t reload) {
    const std::uint64_t elapsed_ticks = reload - value; // 0 .. reload
    return milliseconds * 1000U + (elapsed_ticks * 1000U) / (std::uint64_t{reload} + 1U);
}

} // namespace hal::cortex_m
