#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>

#include "hal/stm32/usart_math.hpp"

namespace {
using hal::stm32::usart_brr;

/// The baud rate a BRR value really gives: f_ck / USARTDIV, rounded.
constexpr std::uint32_t usart_actual_baud(std::uint32_t pclk_hz, std::uint32_t brr) {
    return (pclk_hz + brr / 2U) / brr;
}

/// Error of the real baud rate against the requested one, in parts per thousand (signed).
constexpr std::int32_t usart_baud_error_permille(std::uint32_t pclk_hz, std::uint32_t baud) {
    const std::int64_t actual = usart_actual_baud(pclk_hz, usart_brr(pclk_hz, baud));
    return static_cast<std::int32_t>((actual - std::int64_t{baud}) * 1000 / std::int64_t{baud});
}

TEST(UsartBaud, MatchesTheReferenceManualExamples) {
    // RM0008 Table 192 (fPCLK = 72 MHz, 115200 baud): USARTDIV 39.0625 -> mantissa 39,
    // fraction 1 -> BRR 0x271.
    EXPECT_EQ(usart_brr(72'000'000, 115'200), 0x271U);
    // RM0008 Table 192 (fPCLK = 36 MHz, 9600 baud): USARTDIV 234.375 -> BRR 0xEA6.
    EXPECT_EQ(usart_brr(36'000'000, 9'600), 0xEA6U);
    // 100 MHz APB2 (Black Pill), 115200: USARTDIV 54.25 -> 0x364.
    EXPECT_EQ(usart_brr(100'000'000, 115'200), 0x364U);
}

TEST(UsartBaud, DefaultConsoleRateIsWithinOnePercentOnEveryClock) {
    // Every clock a board here can end up on, including the HSI fallbacks (8 and 16 MHz). The
    // worst is the Blue Pill's 8 MHz fallback: BRR 69 gives 115942 baud, +0.64 %.
    for (std::uint32_t pclk :
         {8'000'000U, 16'000'000U, 24'000'000U, 72'000'000U, 84'000'000U, 100'000'000U}) {
        SCOPED_TRACE(testing::Message() << pclk << " Hz");
        ASSERT_TRUE(hal::stm32::usart_brr_valid(pclk, 115'200));
        EXPECT_LE(std::abs(usart_baud_error_permille(pclk, 115'200)), 6);
    }
}

TEST(UsartBaud, FastRatesStayInsideTheReceiverTolerance) {
    // RM0008 §27.3.5: with 16x oversampling the receiver tolerates about 3.75 % in total; keep
    // our side under 1 %. 460800 from the 16 MHz HSI is 0.7 % slow: usable, and the worst here.
    for (std::uint32_t pclk : {16'000'000U, 24'000'000U, 72'000'000U, 84'000'000U, 100'000'000U}) {
        for (std::uint32_t baud : {9'600U, 57'600U, 230'400U, 460'800U}) {
            SCOPED_TRACE(testing::Message() << pclk << " Hz, " << baud << " baud");
            ASSERT_TRUE(hal::stm32::usart_brr_valid(pclk, baud));
            EXPECT_LE(std::abs(usart_baud_error_permille(pclk, baud)), 10);
        }
    }
    EXPECT_EQ(std::abs(usart_baud_error_permille(16'000'000, 460'800)), 7);
}

TEST(UsartBaud, TheBoardsReachNineHundredKilobaudWithinHalfAPercent) {
    // docs/protocol.md, "Baud rates": USART1 runs from APB2, 100 MHz on the Black Pill and
    // 72 MHz on the Blue Pill. 921600 baud: BRR 109 gives 917431 (-0.45 %), BRR 78 923077
    // (+0.16 %); 1 and 2 Mbaud are exact on both.
    EXPECT_EQ(hal::stm32::usart_brr(100'000'000, 921'600), 109U);
    EXPECT_EQ(usart_baud_error_permille(100'000'000, 921'600), -4);
    EXPECT_EQ(hal::stm32::usart_brr(72'000'000, 921'600), 78U);
    EXPECT_EQ(usart_baud_error_permille(72'000'000, 921'600), 1);
    for (std::uint32_t pclk : {72'000'000U, 100'000'000U}) {
        for (std::uint32_t baud : {1'000'000U, 2'000'000U}) {
            EXPECT_EQ(usart_baud_error_permille(pclk, baud), 0) << pclk << " " << baud;
        }
    }
}

TEST(UsartBaud, RejectsBaudRatesTheClockCannotMake) {
    EXPECT_FALSE(hal::stm32::usart_brr_valid(8'000'000, 0));
    EXPECT_FALSE(hal::stm32::usart_brr_valid(8'000'000, 1'000'000)); // USARTDIV < 1
    EXPECT_FALSE(hal::stm32::usart_brr_valid(100'000'000, 300));     // BRR > 16 bits
}

} // namespace
