#include <gtest/gtest.h>

#include "hal/cortex_m/systick_math.hpp"

namespace {
using namespace hal::cortex_m;

TEST(SysTickMath, ReloadGivesAOneMillisecondPeriod) {
    EXPECT_EQ(systick_reload_1khz(168'000'000), 167'999U);
    EXPECT_EQ(systick_reload_1khz(24'000'000), 23'999U);
    EXPECT_TRUE(systick_reload_fits(168'000'000));

    // 24-bit reload: 16.777216 GHz / 1000 would not fit; anything real does.
    EXPECT_FALSE(systick_reload_fits(999));
}

TEST(SysTickMath, MicrosecondsCombineTheMillisecondCountAndTheCounter) {
    const std::uint32_t reload = systick_reload_1khz(100'000'000); // 99'999
    EXPECT_EQ(systick_micros(0, reload, reload), 0U);              // just reloaded
    EXPECT_EQ(systick_micros(5, 0, reload), 5'999U);               // about to wrap
    EXPECT_EQ(systick_micros(5, reload - 50'000, reload), 5'500U); // half way
}

TEST(SysTickMath, IsMonotonicWithinAMillisecond) {
    const std::uint32_t reload = systick_reload_1khz(72'000'000);
    std::uint64_t last = 0;
    for (std::uint32_t value = reload + 1; value-- > 0;) { // the counter counts down
        const std::uint64_t us = systick_micros(3, value, reload);
        ASSERT_GE(us, last);
        last = us;
    }
    EXPECT_LT(last, systick_micros(4, reload, reload) + 1);
}

// The 32-bit form against the plain 64-bit formula, at the boards' clocks and the largest
// 24-bit reload, for every counter value (the largest reload: every 7th).
TEST(SysTickMath, ThirtyTwoBitFormEqualsTheSixtyFourBitFormula) {
    for (const std::uint32_t reload :
         {systick_reload_1khz(8'000'000), systick_reload_1khz(24'000'000),
          systick_reload_1khz(72'000'000), systick_reload_1khz(100'000'000),
          systick_reload_1khz(168'000'000), std::uint32_t{0x00FFFFFF}}) {
        const std::uint32_t step = reload > 1'000'000U ? 7U : 1U;
        for (std::uint32_t value = 0; value <= reload; value += step) {
            const std::uint64_t expected =
                7'000U + (std::uint64_t{reload - value} * 1000U) / (std::uint64_t{reload} + 1U);
            ASSERT_EQ(systick_micros(7, value, reload), expected) << reload << " " << value;
        }
    }
}

} // namespace
