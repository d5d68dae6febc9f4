#pragma once
// What a clock-tree bring-up achieved, shared by the F1 and F4 families.
#include <cstdint>

namespace hal::stm32 {

enum class ClockSource : std::uint8_t { Hsi, HsePll, Emulated };

/// Why the requested clock tree was not reached (ClockFault::None when it was).
enum class ClockFault : std::uint8_t {
    None,
    HseTimeout,    ///< HSERDY never set: crystal missing or broken
    PllTimeout,    ///< PLLRDY never set
    SwitchTimeout, ///< SWS never showed the PLL as system clock
    VosTimeout,    ///< (F4) VOSRDY never set after the PLL started
};

struct ClockTree {
    ClockSource source;
    ClockFault fault;
    std::uint32_t sysclk_hz;
    std::uint32_t apb1_hz;
    std::uint32_t apb2_hz;
};

constexpr const char* to_string(ClockFault fault) {
    switch (fault) {
    case ClockFault::None: return "none";
    case ClockFault::HseTimeout: return "HSE did not start";
    case ClockFault::PllTimeout: return "PLL did not lock";
    case ClockFault::SwitchTimeout: return "switch to PLL timed out";
    case ClockFault::VosTimeout: return "voltage scaling not ready";
    }
    return "unknown";
}

constexpr const char* to_string(ClockSource source) {
    switch (source) {
    case ClockSource::Hsi: return "HSI";
    case ClockSource::HsePll: return "HSE+PLL";
    case ClockSource::Emulated: return "emulated (QEMU models no RCC)";
    }
    return "unknown";
}

/// Bound on every ready-bit poll, in reads. From the 16 MHz HSI each poll takes at least ~6
/// cycles, so this is over 30 ms: above the HSE start-up times the datasheets give (2 ms typ.)
/// and the PLL lock time (~0.3 ms).
inline constexpr std::uint32_t kReadyPollLimit = 100'000;

} // namespace hal::stm32
