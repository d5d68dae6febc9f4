#include "hal/linux/monotonic_clock.hpp"

#include <time.h>

#include <cerrno>

namespace hal::linux_os {
namespace {

std::uint64_t monotonic_ns() {
    timespec ts{};
    (void)clock_gettime(CLOCK_MONOTONIC, &ts); // cannot fail for CLOCK_MONOTONIC on Linux
    return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000U +
           static_cast<std::uint64_t>(ts.tv_nsec);
}

void sleep_until_ns(std::uint64_t deadline_ns) {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000U);
    ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000U);
    // EINTR: a signal came; sleep on to the same deadline (bounded: the deadline does not move).
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
}

} // namespace

MonotonicClock::MonotonicClock() : origin_ns_{monotonic_ns()} {}

std::uint64_t MonotonicClock::now_us() const {
    return (monotonic_ns() - origin_ns_) / 1000U;
}

void MonotonicClock::delay_us(std::uint32_t us) const {
    sleep_until_ns(monotonic_ns() + std::uint64_t{us} * 1000U);
}

void MonotonicClock::sleep_until_us(std::uint64_t t_us) const {
    sleep_until_ns(origin_ns_ + t_us * 1000U);
}

} // namespace hal::linux_os
