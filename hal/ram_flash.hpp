#pragma once
// A flash region in RAM with the rules of the real controllers (hal/flash.hpp): erase sets the
// whole region to 0xFF, programming is in half-words, on program-unit boundaries, and only into
// erased cells (the STM32F1 refuses the others with PGERR; the model refuses them on both).
// The QEMU images store the calibration record here (QEMU models no flash controller), and the
// host tests derive their power-loss model from it.
#include <cstddef>
#include <cstdint>

#include "hal/flash.hpp"

namespace hal {

template <std::size_t N> class RamFlash {
    static_assert(N % kFlashProgramUnit == 0, "a whole number of program units");

  public:
    RamFlash() { fill(0xFF); }

    [[nodiscard]] std::size_t size() const { return N; }
    [[nodiscard]] const std::uint8_t* data() const { return cells_; }

    FlashStatus erase() {
        fill(0xFF);
        ++erases_;
        return {};
    }

    FlashStatus program(std::size_t offset, const std::uint8_t* bytes, std::size_t n) {
        if (!flash_range_ok(N, offset, n)) {
            return Err{FlashError::OutOfRange};
        }
        for (std::size_t i = 0; i < n; i += kFlashProgramUnit) {
            if (cells_[offset + i] != 0xFF || cells_[offset + i + 1] != 0xFF) {
                return Err{FlashError::ProgramError};
            }
            cells_[offset + i] = bytes[i];
            cells_[offset + i + 1] = bytes[i + 1];
        }
        return {};
    }

    /// Erase operations so far (a test checks that a save erases once, a load never).
    [[nodiscard]] std::uint32_t erases() const { return erases_; }

  protected:
    void fill(std::uint8_t v) {
        for (std::uint8_t& c : cells_) {
            c = v;
        }
    }
    std::uint8_t cells_[N]{};
    std::uint32_t erases_ = 0;
};

static_assert(is_flash_region_v<RamFlash<16>>);

} // namespace hal
