#include <gtest/gtest.h>

#include "hal/stm32f1/rcc.hpp"
#include "hal/stm32f4/clock_config.hpp"

namespace {
using hal::stm32f4::PllConfig;

TEST(Stm32f4Pll, BlackPillConfigGives100MHzFromThe25MHzCrystal) {
    const PllConfig c = hal::stm32f4::kBlackPillPll;
    EXPECT_EQ(hal::stm32f4::pll_vco_in_hz(25'000'000, c), 1'000'000U);
    EXPECT_EQ(hal::stm32f4::pll_vco_out_hz(25'000'000, c), 200'000'000U);
    EXPECT_EQ(hal::stm32f4::pll_sysclk_hz(25'000'000, c), 100'000'000U);
    EXPECT_TRUE(hal::stm32f4::pll_valid(25'000'000, c));
}

TEST(Stm32f4Pll, RejectsConfigurationsOutsideTheReferenceManualLimits) {
    // VCO input below 1 MHz (25 MHz / 50).
    EXPECT_FALSE(hal::stm32f4::pll_valid(25'000'000, {50, 200, 2, 4}));
    // VCO output above 432 MHz.
    EXPECT_FALSE(hal::stm32f4::pll_valid(25'000'000, {25, 433, 2, 4}));
    // SYSCLK above the F411's 100 MHz.
    EXPECT_FALSE(hal::stm32f4::pll_valid(25'000'000, {25, 432, 4, 9}));
    // PLLP must be 2, 4, 6 or 8.
    EXPECT_FALSE(hal::stm32f4::pll_valid(25'000'000, {25, 200, 3, 4}));
    // A common valid alternative: 25 / 25 * 384 / 4 = 96 MHz (48 MHz USB with Q = 8).
    EXPECT_TRUE(hal::stm32f4::pll_valid(25'000'000, {25, 384, 4, 8}));
}

TEST(Stm32f4Pll, PllcfgrFieldsSitWhereRm0383PutsThem) {
    // M=25 [5:0], N=200 [14:6], P=2 -> 00 [17:16], SRC=HSE bit 22, Q=4 [27:24].
    EXPECT_EQ(hal::stm32f4::pllcfgr_value({25, 200, 2, 4}),
              25U | (200U << 6) | (0U << 16) | (1U << 22) | (4U << 24));
    EXPECT_EQ(hal::stm32f4::pllcfgr_value({8, 336, 8, 7}) & (3U << 16), 3U << 16);
}

TEST(Stm32f4Flash, WaitStatesFollowRm0383Table5At3V3) {
    EXPECT_EQ(hal::stm32f4::flash_latency(16'000'000), 0U);
    EXPECT_EQ(hal::stm32f4::flash_latency(30'000'000), 0U);
    EXPECT_EQ(hal::stm32f4::flash_latency(30'000'001), 1U);
    EXPECT_EQ(hal::stm32f4::flash_latency(84'000'000), 2U);
    EXPECT_EQ(hal::stm32f4::flash_latency(100'000'000), 3U);
}

TEST(Stm32f1Clock, PllmulFieldEncodesTheMultiplierMinusTwo) {
    EXPECT_EQ(hal::stm32f1::pllmul_field(9), 0x7U << 18); // RM0008: 0111 = PLL input x 9
    EXPECT_EQ(hal::stm32f1::pllmul_field(2), 0x0U << 18);
    EXPECT_EQ(hal::stm32f1::pllmul_field(16), 0xEU << 18);
}

TEST(Stm32f1Flash, WaitStatesFollowRm0008) {
    EXPECT_EQ(hal::stm32f1::flash_latency(8'000'000), 0U);
    EXPECT_EQ(hal::stm32f1::flash_latency(24'000'000), 0U);
    EXPECT_EQ(hal::stm32f1::flash_latency(48'000'000), 1U);
    EXPECT_EQ(hal::stm32f1::flash_latency(72'000'000), 2U);
}

} // namespace
