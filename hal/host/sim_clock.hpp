#pragma once
// Simulated clock for host runs: time advances only when someone waits, so a bring-up with
// 100 ms resets runs instantly and deterministically. Satisfies hal::is_clock.
#include <cstdint>

#include "hal/clock.hpp"

namespace hal::host {

class SimClock {
  public:
    explicit SimClock(std::uint64_t start_us = 0) : now_us_{start_us} {}

    /// Virtual microseconds since the start.
    [[nodiscard]] std::uint64_t now_us() const { return now_us_; }
    /// Advances virtual time by `us`; never sleeps.
    void delay_us(std::uint32_t us) { now_us_ += us; }
    /// Advances virtual time by a 64-bit amount (a host loop stepping through a recording).
    void advance_us(std::uint64_t us) { now_us_ += us; }
    /// Moves time forward to `t_us`; earlier times are ignored (monotonic).
    void advance_to_us(std::uint64_t t_us) {
        if (t_us > now_us_) {
            now_us_ = t_us;
        }
    }
    /// Total virtual time spent in delay_us/advance since construction.
    [[nodiscard]] std::uint64_t elapsed_us() const { return now_us_ - start_us_; }

  private:
    std::uint64_t now_us_;
    std::uint64_t start_us_ = now_us_;
};

static_assert(is_clock_v<SimClock>);

} // namespace hal::host
