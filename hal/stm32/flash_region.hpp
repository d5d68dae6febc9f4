#pragma once
// Erase and program sequences shared by the STM32F1 flash program/erase controller (FPEC;
// PM0075 §2.3, RM0008 §3.3.3) and the STM32F4 flash interface (RM0383 §3.5), implementing
// hal/flash.hpp over one erase unit. Both controllers have the same key register and keys, the
// same SR/CR offsets, "wait for BSY, then read the error flags" completion and half-word
// programming; a family policy (hal/stm32f1/flash.hpp, hal/stm32f4/flash.hpp) gives its bits,
// its erase command and what memory-mapped reads need around an operation.
//
// Every operation: ready -> BSY clear -> unlock (KEY1 then KEY2, only when LOCK is set; LOCK
// still set after them is Locked) -> sticky flags cleared -> command -> BSY clear -> SR read ->
// command bits off, LOCK -> flags mapped to FlashError -> cells read back.
//
// Waits are bounded by a count of status reads, never by a clock. While the controller is busy
// the CPU stalls on every fetch from the flash bank it runs from (both parts have a single bank),
// so no interrupt is served during an erase: the SysTick millisecond count (an interrupt) stands
// still, a deadline taken from it could never expire, and the application's clock comes out
// short by about the erase time. The counts cover the datasheet's worst
// case at the part's highest clock with the fastest poll the loop can make (running from the ART
// cache or prefetch buffer, not stalled), doubled.
//
// A BSY that never clears ends with Timeout and FLASH_CR untouched: a write to FLASH_CR while BSY
// is set stalls the bus until BSY clears (RM0383 §3.5), so the controller is left unlocked and
// only a reset recovers it.
#include <cstddef>
#include <cstdint>

#include "hal/cortex_m/mmio.hpp"
#include "hal/flash.hpp"

namespace hal::stm32::flash {

/// Offsets and keys common to FLASH_* of the F1 (RM0008 §3.3.3, PM0075 §3) and the F4
/// (RM0383 §3.8).
namespace reg {
inline constexpr std::uintptr_t ACR = 0x00, KEYR = 0x04, SR = 0x0C, CR = 0x10;
inline constexpr std::uint32_t KEY1 = 0x45670123, KEY2 = 0xCDEF89AB;
} // namespace reg

/// The real controller: volatile 32-bit registers, volatile half-word flash cells. (Host tests
/// pass a fake controller with a memory array instead.)
struct MmioAccess {
    static std::uint32_t read(std::uintptr_t address) { return mmio::reg32(address); }
    static void write(std::uintptr_t address, std::uint32_t value) { mmio::reg32(address) = value; }
    static std::uint16_t read16(std::uintptr_t address) {
        return *reinterpret_cast<const volatile std::uint16_t*>(address); // NOLINT: flash cell
    }
    /// Starts the programming of one half-word (PG set). The DSB makes the store complete on the
    /// D-code bus before the next FLASH_SR read on the system bus: the two are not ordered with
    /// each other (ARMv7-M ARM A3.7, memory access order), and a poll ahead of the store would
    /// see BSY clear.
    static void write16(std::uintptr_t address, std::uint16_t value) {
        *reinterpret_cast<volatile std::uint16_t*>(address) = value; // NOLINT: flash cell
        __asm volatile("dsb" ::: "memory");
    }
};

/// Status reads before a wait counts as Timeout.
struct PollLimits {
    std::uint32_t erase;   ///< one erase of the unit (also the wait for an earlier operation)
    std::uint32_t program; ///< one half-word
};

/// The fewest core cycles one poll takes: the FLASH_SR load over the bus, the BSY test, the
/// count and the branch back.
inline constexpr std::uint32_t kMinCyclesPerPoll = 4;

/// Polls covering `max_us` (a datasheet maximum) at `max_core_hz` (the part's highest clock),
/// doubled for margin; saturates at UINT32_MAX.
constexpr std::uint32_t polls_covering(std::uint32_t max_us, std::uint32_t max_core_hz) {
    const std::uint64_t polls = 2ULL * max_us * (max_core_hz / 1'000'000U) / kMinCyclesPerPoll;
    return polls > 0xFFFF'FFFFULL ? 0xFFFF'FFFFU : static_cast<std::uint32_t>(polls);
}

/// One erase unit of on-chip flash (hal/flash.hpp). `Family` is the policy of one part's unit:
///   kInterface, kAddress, kSize        FLASH_* base; the unit's first byte and size on the part
///   kCrLock, kCrProgram                FLASH_CR LOCK; the bits that enable half-word writes
///   kSrBusy, kSrSticky                 FLASH_SR BSY; every flag written 1 to clear
///   kSrWriteProtected, kSrProgramError the flags behind WriteProtected and ProgramError
///   kPolls                             PollLimits of the part
///   ready<Access>()                    false when no operation could complete (F1: HSI off)
///   start_erase<Access>()              the erase command for the unit, STRT last
///   bypass_read_cache<Access>()        before an operation; returns what to restore
///   refresh_read_cache<Access>(saved)  after it: memory-mapped reads see the new contents
/// `Access` is MmioAccess on the part, a fake controller in host tests.
template <class Family, class Access = MmioAccess> class Region {
  public:
    /// `address`: where the cells are read and programmed: the unit's own address on the part;
    /// a fake's memory array in host tests (the erase command names the unit either way).
    explicit Region(std::uintptr_t address = Family::kAddress, PollLimits polls = Family::kPolls)
        : address_{address}, polls_{polls} {}

    [[nodiscard]] std::size_t size() const { return Family::kSize; }
    [[nodiscard]] const std::uint8_t* data() const {
        return reinterpret_cast<const std::uint8_t*>(address_); // NOLINT: memory-mapped flash
    }

    /// The whole unit to 0xFF, then every half-word read back as 0xFFFF (else Verify).
    FlashStatus erase() {
        const std::uint32_t saved = Family::template bypass_read_cache<Access>();
        const FlashStatus s = erase_unit();
        Family::template refresh_read_cache<Access>(saved);
        return s;
    }

    /// `n` bytes at `offset` (both multiples of kFlashProgramUnit, inside the unit; else
    /// OutOfRange before any register access), into cells that read 0xFFFF (else ProgramError,
    /// as the RAM model: the F4 would AND the bits in, the F1 refuses with PGERR). Each half-word
    /// is read back (else Verify). Byte i + 1 is the high byte of half-word i: the bytes read back
    /// in order through data() on the little-endian core.
    FlashStatus program(std::size_t offset, const std::uint8_t* bytes, std::size_t n) {
        if (!flash_range_ok(Family::kSize, offset, n)) {
            return Err{FlashError::OutOfRange};
        }
        // Through the F4 data cache: no stale line, as every operation here ends with its reset.
        for (std::size_t i = 0; i < n; i += kFlashProgramUnit) {
            if (Access::read16(address_ + offset + i) != 0xFFFFU) {
                return Err{FlashError::ProgramError};
            }
        }
        if (n == 0) {
            return {};
        }
        const std::uint32_t saved = Family::template bypass_read_cache<Access>();
        const FlashStatus s = program_cells(offset, bytes, n);
        Family::template refresh_read_cache<Access>(saved);
        return s;
    }

  private:
    static constexpr std::uintptr_t kKeyr = Family::kInterface + reg::KEYR;
    static constexpr std::uintptr_t kSr = Family::kInterface + reg::SR;
    static constexpr std::uintptr_t kCr = Family::kInterface + reg::CR;

    bool wait_idle(std::uint32_t max_polls) {
        for (std::uint32_t i = 0; i < max_polls; ++i) {
            if ((Access::read(kSr) & Family::kSrBusy) == 0) {
                return true;
            }
        }
        return false;
    }

    /// Up to the command: nothing running, unlocked, flags of earlier operations cleared (a
    /// sticky F4 PGSERR would refuse the next programming).
    FlashStatus begin() {
        if (!Family::template ready<Access>() || !wait_idle(polls_.erase)) {
            return Err{FlashError::Timeout};
        }
        if ((Access::read(kCr) & Family::kCrLock) != 0) {
            Access::write(kKeyr, reg::KEY1);
            Access::write(kKeyr, reg::KEY2);
            if ((Access::read(kCr) & Family::kCrLock) != 0) {
                return Err{FlashError::Locked};
            }
        }
        Access::write(kSr, Family::kSrSticky);
        return {};
    }

    /// The outcome of the command that just ended, from its FLASH_SR.
    static FlashStatus outcome(std::uint32_t sr) {
        if ((sr & Family::kSrWriteProtected) != 0) {
            return Err{FlashError::WriteProtected};
        }
        if ((sr & Family::kSrProgramError) != 0) {
            return Err{FlashError::ProgramError};
        }
        return {};
    }

    /// After BSY cleared: the command bits off (a PER left set makes the F1 ignore the next
    /// programming), then LOCK.
    void lock() {
        Access::write(kCr, 0);
        Access::write(kCr, Family::kCrLock);
    }

    FlashStatus erase_unit() {
        if (const FlashStatus s = begin(); !s.ok()) {
            return s;
        }
        Family::template start_erase<Access>();
        if (!wait_idle(polls_.erase)) {
            return Err{FlashError::Timeout};
        }
        const FlashStatus s = outcome(Access::read(kSr));
        lock();
        if (!s.ok()) {
            return s;
        }
        for (std::size_t i = 0; i < Family::kSize; i += kFlashProgramUnit) {
            if (Access::read16(address_ + i) != 0xFFFFU) {
                return Err{FlashError::Verify};
            }
        }
        return {};
    }

    FlashStatus program_cells(std::size_t offset, const std::uint8_t* bytes, std::size_t n) {
        if (const FlashStatus s = begin(); !s.ok()) {
            return s;
        }
        Access::write(kCr, Family::kCrProgram);
        FlashStatus s{};
        for (std::size_t i = 0; i < n && s.ok(); i += kFlashProgramUnit) {
            const std::uintptr_t cell = address_ + offset + i;
            const auto value = static_cast<std::uint16_t>(bytes[i] | (bytes[i + 1] << 8U));
            Access::write16(cell, value);
            if (!wait_idle(polls_.program)) {
                return Err{FlashError::Timeout};
            }
            s = outcome(Access::read(kSr));
            if (s.ok() && Access::read16(cell) != value) {
                s = Err{FlashError::Verify};
            }
        }
        lock();
        return s;
    }

    std::uintptr_t address_;
    PollLimits polls_;
};

} // namespace hal::stm32::flash
