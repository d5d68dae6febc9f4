#pragma once
// Flash region interface: one erase unit of on-chip flash reserved for the application's data
// (the calibration record), read through the memory map, erased whole and programmed in
// half-words. NOR rules: erase sets every byte to 0xFF, programming only writes cells that are
// erased. Every call returns within a bounded time; every failure is one value of FlashError.
//   size()                       bytes in the region (one STM32F1 page, one STM32F4 sector)
//   data()                       the region's bytes, memory-mapped
//   erase()                      the whole region to 0xFF (verified)
//   program(offset, bytes, n)    n bytes at offset; offset and n multiples of kFlashProgramUnit,
//                                the cells erased; read back and compared
// Implemented by hal/stm32f4/flash.hpp, hal/stm32f1/flash.hpp and the RAM model of
// hal/ram_flash.hpp (host tests, QEMU images: QEMU models no flash controller).
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "hal/result.hpp"

namespace hal {

enum class FlashError : std::uint8_t {
    Locked,         ///< the controller stayed locked after the key sequence
    Timeout,        ///< the controller stayed busy beyond the bound
    WriteProtected, ///< the region is write-protected
    ProgramError,   ///< the controller refused (cell not erased, alignment, parallelism, sequence)
    Verify,         ///< the bytes read back differ from the ones written (or not erased)
    OutOfRange,     ///< offset or length outside the region or not a multiple of the unit
};

/// Short stable name for messages: "locked", "timeout", "write_protected", "program_error",
/// "verify", "out_of_range".
constexpr const char* to_string(FlashError e) {
    switch (e) {
    case FlashError::Locked: return "locked";
    case FlashError::Timeout: return "timeout";
    case FlashError::WriteProtected: return "write_protected";
    case FlashError::ProgramError: return "program_error";
    case FlashError::Verify: return "verify";
    case FlashError::OutOfRange: return "out_of_range";
    }
    return "unknown";
}

using FlashStatus = Status<FlashError>;

/// Programming granularity of every implementation: a half-word (the STM32F1 programs only
/// half-words; the F4 is run at 16-bit parallelism).
inline constexpr std::size_t kFlashProgramUnit = 2;

/// True when [offset, offset + n) lies in a region of `size` bytes, on program-unit boundaries.
constexpr bool flash_range_ok(std::size_t size, std::size_t offset, std::size_t n) {
    return offset % kFlashProgramUnit == 0 && n % kFlashProgramUnit == 0 && offset <= size &&
           n <= size - offset;
}

template <class F, class = void> struct is_flash_region : std::false_type {};

template <class F>
struct is_flash_region<
    F, std::void_t<decltype(std::declval<const F&>().size()),
                   decltype(std::declval<const F&>().data()), decltype(std::declval<F&>().erase()),
                   decltype(std::declval<F&>().program(
                       std::size_t{}, std::declval<const std::uint8_t*>(), std::size_t{}))>>
    : std::bool_constant<
          std::is_same_v<decltype(std::declval<F&>().erase()), FlashStatus> &&
          std::is_same_v<decltype(std::declval<const F&>().data()), const std::uint8_t*>> {};

template <class F> inline constexpr bool is_flash_region_v = is_flash_region<F>::value;

} // namespace hal
