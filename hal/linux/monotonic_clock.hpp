#pragma once
// The clock of a Linux host: CLOCK_MONOTONIC (never set back, not slewed by NTP steps), in
// microseconds since the clock was made. delay_us() and sleep_until_us() sleep on an absolute
// deadline (clock_nanosleep, TIMER_ABSTIME), so a signal that interrupts the sleep neither
// shortens it nor stretches it: every wait ends at its deadline. Satisfies hal::is_clock.
#include <cstdint>

#include "hal/clock.hpp"

namespace hal::linux_os {

class MonotonicClock {
  public:
    MonotonicClock();

    /// Microseconds since construction.
    [[nodiscard]] std::uint64_t now_us() const;
    /// Waits at least `us`.
    void delay_us(std::uint32_t us) const;
    /// Waits until now_us() >= t_us (returns at once for a time already past).
    void sleep_until_us(std::uint64_t t_us) const;

  private:
    std::uint64_t origin_ns_;
};

static_assert(is_clock_v<MonotonicClock>);

} // namespace hal::linux_os
