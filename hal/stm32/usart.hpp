#pragma once
// Polled STM32 USART, 8N1. The register layout (SR +0x00, DR +0x04, BRR +0x08, CR1 +0x0C) is the
// same on the F1 and F4 families (RM0008 §27.6, RM0383 §19.6). Satisfies hal::is_byte_sink and
// hal::is_byte_source. Pins and the peripheral clock are the board's job.
#include <cstddef>
#include <cstdint>

#include "hal/cortex_m/mmio.hpp"
#include "hal/stm32/usart_math.hpp"

namespace hal::stm32 {

class Usart {
  public:
    static constexpr std::uintptr_t SR = 0x00;
    static constexpr std::uintptr_t DR = 0x04;
    static constexpr std::uintptr_t BRR = 0x08;
    static constexpr std::uintptr_t CR1 = 0x0C;
    static constexpr std::uint32_t SR_PE = 1U << 0;
    static constexpr std::uint32_t SR_FE = 1U << 1;
    static constexpr std::uint32_t SR_NE = 1U << 2;
    static constexpr std::uint32_t SR_ORE = 1U << 3;
    static constexpr std::uint32_t SR_RXNE = 1U << 5;
    static constexpr std::uint32_t SR_TC = 1U << 6;
    static constexpr std::uint32_t SR_TXE = 1U << 7;
    static constexpr std::uint32_t CR1_RE = 1U << 2;
    static constexpr std::uint32_t CR1_TE = 1U << 3;
    static constexpr std::uint32_t CR1_UE = 1U << 13;

    /// Bound on the TXE wait per byte, in polls: far longer than one character at 1200 baud at
    /// the fastest core clock here, so it only trips when the peripheral is dead or unclocked.
    static constexpr std::uint32_t kTxPollLimit = 2'000'000;

    explicit constexpr Usart(std::uintptr_t base) : base_{base} {}

    /// 8N1 at `baud` from the peripheral clock feeding this USART. False when the clock cannot
    /// produce that baud rate.
    bool configure(std::uint32_t pclk_hz, std::uint32_t baud) {
        if (!usart_brr_valid(pclk_hz, baud)) {
            return false;
        }
        mmio::reg32(base_ + CR1) = 0;
        mmio::reg32(base_ + BRR) = usart_brr(pclk_hz, baud);
        mmio::reg32(base_ + CR1) = CR1_UE | CR1_TE | CR1_RE;
        return true;
    }

    /// Writes every byte, waiting (bounded) for TXE before each. Bytes that time out are
    /// dropped and counted in tx_timeouts().
    void write(const std::uint8_t* data, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            if (!wait_tx_empty()) {
                ++tx_timeouts_;
                continue;
            }
            mmio::reg32(base_ + DR) = data[i];
        }
    }

    void write(const char* text) {
        for (; *text != '\0'; ++text) {
            const auto byte = static_cast<std::uint8_t>(*text);
            write(&byte, 1);
        }
    }

    /// Waits (bounded) until the last byte has left the shift register.
    void flush() {
        for (std::uint32_t i = 0; i < kTxPollLimit; ++i) {
            if ((mmio::reg32(base_ + SR) & SR_TC) != 0U) {
                return;
            }
        }
    }

    /// Non-blocking: true and the byte when one was received. Overrun/framing/noise errors
    /// are cleared (SR read then DR read) and counted in rx_errors().
    bool read(std::uint8_t& byte) {
        const std::uint32_t sr = mmio::reg32(base_ + SR);
        if ((sr & (SR_ORE | SR_FE | SR_NE | SR_PE)) != 0U) {
            ++rx_errors_;
        }
        if ((sr & (SR_RXNE | SR_ORE)) == 0U) {
            return false;
        }
        byte = static_cast<std::uint8_t>(mmio::reg32(base_ + DR) & 0xFFU);
        return (sr & SR_RXNE) != 0U;
    }

    [[nodiscard]] std::uint32_t tx_timeouts() const { return tx_timeouts_; }
    [[nodiscard]] std::uint32_t rx_errors() const { return rx_errors_; }

  private:
    bool wait_tx_empty() const {
        for (std::uint32_t i = 0; i < kTxPollLimit; ++i) {
            if ((mmio::reg32(base_ + SR) & SR_TXE) != 0U) {
                return true;
            }
        }
        return false;
    }

    std::uintptr_t base_;
    std::uint32_t tx_timeouts_ = 0;
    std::uint32_t rx_errors_ = 0;
};

} // namespace hal::stm32
