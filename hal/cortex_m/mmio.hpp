#pragma once
// Memory-mapped register access. The one place an address becomes a reference; everything above
// uses named registers (reg32(base + OFFSET)). Volatile 32-bit accesses only.
#include <cstdint>

namespace hal::mmio {

[[nodiscard]] inline volatile std::uint32_t& reg32(std::uintptr_t address) {
    return *reinterpret_cast<volatile std::uint32_t*>(address); // NOLINT: MMIO by definition
}

/// One read, value returned (also used for its side effect: a read-back after a clock enable
/// makes sure the write has reached the peripheral before the next access).
inline std::uint32_t read(std::uintptr_t address) {
    return reg32(address);
}

/// Read-modify-write: clears `clear` bits, then sets `set` bits.
inline void modify(std::uintptr_t address, std::uint32_t clear, std::uint32_t set) {
    volatile std::uint32_t& r = reg32(address);
    r = (r & ~clear) | set;
}

} // namespace hal::mmio
