#pragma once
// The bounded ready-bit wait of the STM32 clock trees (RM0008 §7, RM0383 §6): polls a register
// until (value & mask) == expected, at most stm32::kReadyPollLimit reads.
#include <cstdint>

#include "hal/cortex_m/mmio.hpp"
#include "hal/stm32/clock_result.hpp"

namespace hal::stm32 {

/// True when the bits came within the bound; false on timeout.
inline bool wait_bits(std::uintptr_t address, std::uint32_t mask, std::uint32_t expected) {
    for (std::uint32_t i = 0; i < kReadyPollLimit; ++i) {
        if ((mmio::reg32(address) & mask) == expected) {
            return true;
        }
    }
    return false;
}

} // namespace hal::stm32
