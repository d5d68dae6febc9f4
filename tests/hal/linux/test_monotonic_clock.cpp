// The CLOCK_MONOTONIC clock of hal/linux: a hal clock whose waits last at least as asked.
#include <gtest/gtest.h>

#include "hal/linux/monotonic_clock.hpp"

namespace {

using hal::linux_os::MonotonicClock;

static_assert(hal::is_clock_v<MonotonicClock>);

TEST(MonotonicClock, StartsNearZeroAndNeverGoesBack) {
    const MonotonicClock clock;
    std::uint64_t last = clock.now_us();
    EXPECT_LT(last, 1'000'000U);
    for (int i = 0; i < 1000; ++i) {
        const std::uint64_t now = clock.now_us();
        EXPECT_GE(now, last);
        last = now;
    }
}

TEST(MonotonicClock, DelayWaitsAtLeastAsLongAsAsked) {
    const MonotonicClock clock;
    const std::uint64_t before = clock.now_us();
    clock.delay_us(2000);
    EXPECT_GE(clock.now_us() - before, 2000U);
}

TEST(MonotonicClock, SleepUntilReachesTheDeadlineAndReturnsAtOnceForAPastOne) {
    const MonotonicClock clock;
    const std::uint64_t deadline = clock.now_us() + 3000;
    clock.sleep_until_us(deadline);
    EXPECT_GE(clock.now_us(), deadline);
    const std::uint64_t before = clock.now_us();
    clock.sleep_until_us(0);
    EXPECT_LT(clock.now_us() - before, 100'000U); // generous: a loaded CI machine
}

} // namespace
