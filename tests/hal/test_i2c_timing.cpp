// STM32 I2C v1 timing registers (RM0008 §26.6.8-9, RM0383 §18.6.8-9) for the two boards.
#include <gtest/gtest.h>

#include "hal/stm32/i2c_v1_timing.hpp"

namespace {

using hal::stm32::i2c_v1::compute_timing;

TEST(I2cV1Timing, BluePillAt36MHzGivesTheReferenceManualValues) {
    const auto sm = compute_timing(36'000'000, 100'000, 36);
    ASSERT_TRUE(sm.ok);
    EXPECT_FALSE(sm.fast);
    EXPECT_EQ(sm.freq_mhz, 36u);
    EXPECT_EQ(sm.ccr, 180u);  // 36 MHz / (2 * 100 kHz)
    EXPECT_EQ(sm.trise, 37u); // 1000 ns / 27.8 ns + 1
    EXPECT_EQ(sm.actual_hz, 100'000u);
    const auto fm = compute_timing(36'000'000, 400'000, 36);
    ASSERT_TRUE(fm.ok);
    EXPECT_TRUE(fm.fast);
    EXPECT_EQ(fm.ccr, 30u);   // 36 MHz / (3 * 400 kHz)
    EXPECT_EQ(fm.trise, 11u); // 300 ns / 27.8 ns + 1
    EXPECT_EQ(fm.actual_hz, 400'000u);
}

TEST(I2cV1Timing, BlackPillAt50MHzNeverExceedsTheRequestedRate) {
    const auto sm = compute_timing(50'000'000, 100'000, 50);
    ASSERT_TRUE(sm.ok);
    EXPECT_EQ(sm.ccr, 250u);
    EXPECT_EQ(sm.trise, 51u);
    const auto fm = compute_timing(50'000'000, 400'000, 50);
    ASSERT_TRUE(fm.ok);
    EXPECT_EQ(fm.ccr, 42u); // 41.7 rounded up
    EXPECT_EQ(fm.trise, 16u);
    EXPECT_LE(fm.actual_hz, 400'000u);
    EXPECT_GT(fm.actual_hz, 390'000u);
}

TEST(I2cV1Timing, RejectsWhatThePeripheralCannotDo) {
    EXPECT_FALSE(compute_timing(72'000'000, 100'000, 36).ok) << "APB1 above the F103 limit";
    EXPECT_FALSE(compute_timing(1'000'000, 100'000, 50).ok) << "FREQ below 2 MHz";
    EXPECT_FALSE(compute_timing(3'000'000, 400'000, 50).ok) << "fast mode needs 4 MHz";
    EXPECT_FALSE(compute_timing(36'000'000, 1'000'000, 36).ok) << "fast-mode plus not supported";
    EXPECT_FALSE(compute_timing(36'000'000, 0, 36).ok);
    EXPECT_TRUE(compute_timing(2'000'000, 100'000, 50).ok);
    EXPECT_EQ(compute_timing(2'000'000, 100'000, 50).ccr, 10u);
}

TEST(I2cV1Timing, ByteTimeBoundsTheEventTimeout) {
    EXPECT_EQ(hal::stm32::i2c_v1::byte_time_us(compute_timing(36'000'000, 100'000, 36)), 90u);
    EXPECT_EQ(hal::stm32::i2c_v1::byte_time_us(compute_timing(36'000'000, 400'000, 36)), 23u);
}

} // namespace
