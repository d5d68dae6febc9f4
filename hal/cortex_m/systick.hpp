#pragma once
// SysTick time base: a 1 kHz interrupt counts milliseconds; now_us() adds the sub-millisecond
// part from the down-counter. Satisfies hal::is_clock (hal/clock.hpp).
#include <cstdint>

namespace hal::cortex_m {

class SysTickClock {
  public:
    /// Starts the 1 kHz tick from the core clock. False when the clock cannot be represented
    /// in the 24-bit reload (then the clock stays stopped and delay_us falls back to a loop).
    bool start(std::uint32_t core_clock_hz);

    /// Monotonic microseconds since start().
    [[nodiscard]] std::uint64_t now_us() const;

    /// Busy-waits at least `us` microseconds. Bounded even when the tick is not running.
    void delay_us(std::uint32_t us) const;

    [[nodiscard]] std::uint32_t core_clock_hz() const { return core_clock_hz_; }

  private:
    std::uint32_t core_clock_hz_ = 0;
    std::uint32_t reload_ = 0;
    bool running_ = false;
};

} // namespace hal::cortex_m
