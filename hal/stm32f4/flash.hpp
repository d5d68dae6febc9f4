#pragma once
// Sector 7 of the STM32F411CE "Black Pill" (128 KB at 0x08060000, the last sector of the 512 KB
// part, RM0383 §3.3 flash module organisation) as a hal/flash.hpp region: the application's
// calibration record. The linker script (firmware/boards/stm32f411_blackpill/stm32f411ce.ld) keeps
// the image out of it and asserts the address. Sequences in hal/stm32/flash_region.hpp; this file
// is the F4 part:
//   - erase: SER with SNB = 7, PSIZE x32, then STRT (RM0383 §3.5.3 sector erase). x32 is allowed
//     at 2.7-3.6 V (RM0383 §3.5.2, the board runs at 3.3 V) and is the fastest: DS10314 gives
//     1 s typical, 2 s at most for a 128 KB sector.
//   - program: PG with PSIZE x16 and one half-word store per unit (RM0383 §3.5.4): a store whose
//     size differs from PSIZE is refused with PGPERR, and hal/flash.hpp programs half-words.
//     DS10314: 100 us at most per write.
//   - errors: WRPERR -> WriteProtected; PGAERR, PGPERR, PGSERR, OPERR -> ProgramError (OPERR is
//     only raised with ERRIE set, which this driver leaves clear; mapped all the same). RDERR
//     (a read of a PCROP sector) is cleared with the others but is not this unit's outcome.
//   - reads: the ART data cache (8 lines of 128 bits, RM0383 §3.4.2) is not updated by an erase
//     or a programming, so memory-mapped reads could return the old contents. DCEN is cleared
//     for the operation (its own read-backs go to the array), then DCRST is pulsed (written only
//     while the cache is disabled, RM0383 §3.8.1) and DCEN restored as it was. The instruction
//     cache needs nothing: no code runs from the unit.
#include <cstddef>
#include <cstdint>

#include "hal/flash.hpp"
#include "hal/stm32/flash_region.hpp"
#include "hal/stm32f4/rcc.hpp"

namespace hal::stm32f4 {

/// Flash interface registers (RM0383 §2.3 memory map: AHB1, 0x40023C00).
inline constexpr std::uintptr_t FLASH_INTERFACE = 0x40023C00;
static_assert(FLASH_INTERFACE + stm32::flash::reg::ACR == FLASH_ACR);

// FLASH_ACR (RM0383 §3.8.1; DCEN in rcc.hpp), FLASH_SR (§3.8.4), FLASH_CR (§3.8.5).
inline constexpr std::uint32_t FLASH_ACR_DCRST = 1U << 12;
inline constexpr std::uint32_t FLASH_SR_EOP = 1U << 0, FLASH_SR_OPERR = 1U << 1,
                               FLASH_SR_WRPERR = 1U << 4, FLASH_SR_PGAERR = 1U << 5,
                               FLASH_SR_PGPERR = 1U << 6, FLASH_SR_PGSERR = 1U << 7,
                               FLASH_SR_RDERR = 1U << 8, FLASH_SR_BSY = 1U << 16;
inline constexpr std::uint32_t FLASH_CR_PG = 1U << 0, FLASH_CR_SER = 1U << 1,
                               FLASH_CR_STRT = 1U << 16, FLASH_CR_LOCK = 1U << 31;
/// PSIZE[9:8]: 00 x8, 01 x16, 10 x32, 11 x64.
inline constexpr std::uint32_t FLASH_CR_PSIZE_X16 = 1U << 8, FLASH_CR_PSIZE_X32 = 2U << 8;

/// SNB[6:3], the sector an erase acts on (0..7 on the F411).
constexpr std::uint32_t flash_cr_snb(std::uint32_t sector) {
    return (sector & 0xFU) << 3;
}

/// The family policy of stm32::flash::Region for sector 7.
struct FlashSector7Policy {
    static constexpr std::uintptr_t kInterface = FLASH_INTERFACE;
    static constexpr std::uintptr_t kAddress = 0x08060000;
    static constexpr std::size_t kSize = std::size_t{128} * 1024U;
    static constexpr std::uint32_t kSector = 7;

    static constexpr std::uint32_t kCrLock = FLASH_CR_LOCK;
    static constexpr std::uint32_t kCrProgram = FLASH_CR_PG | FLASH_CR_PSIZE_X16;
    static constexpr std::uint32_t kSrBusy = FLASH_SR_BSY;
    static constexpr std::uint32_t kSrWriteProtected = FLASH_SR_WRPERR;
    static constexpr std::uint32_t kSrProgramError =
        FLASH_SR_PGAERR | FLASH_SR_PGPERR | FLASH_SR_PGSERR | FLASH_SR_OPERR;
    static constexpr std::uint32_t kSrSticky =
        FLASH_SR_EOP | FLASH_SR_RDERR | kSrWriteProtected | kSrProgramError;

    /// DS10314 worst cases (128 KB sector erase at x32: 2 s; one write: 100 us) at 100 MHz.
    static constexpr stm32::flash::PollLimits kPolls{
        stm32::flash::polls_covering(2'000'000, 100'000'000),
        stm32::flash::polls_covering(100, 100'000'000)};

    template <class Access> static bool ready() { return true; }

    template <class Access> static void start_erase() {
        constexpr std::uint32_t command = FLASH_CR_SER | flash_cr_snb(kSector) | FLASH_CR_PSIZE_X32;
        Access::write(kInterface + stm32::flash::reg::CR, command);
        Access::write(kInterface + stm32::flash::reg::CR, command | FLASH_CR_STRT);
    }

    /// DCEN off for the operation; returns whether it was on.
    template <class Access> static std::uint32_t bypass_read_cache() {
        const std::uint32_t acr = Access::read(FLASH_ACR);
        Access::write(FLASH_ACR, acr & ~FLASH_ACR_DCEN);
        return acr & FLASH_ACR_DCEN;
    }

    /// DCRST pulsed with the cache disabled, then DCEN as it was.
    template <class Access> static void refresh_read_cache(std::uint32_t dcen) {
        const std::uint32_t acr = Access::read(FLASH_ACR) & ~(FLASH_ACR_DCEN | FLASH_ACR_DCRST);
        Access::write(FLASH_ACR, acr | FLASH_ACR_DCRST);
        Access::write(FLASH_ACR, acr);
        if (dcen != 0) {
            Access::write(FLASH_ACR, acr | FLASH_ACR_DCEN);
        }
    }
};

/// Sector 7 over any register access (host tests pass a fake controller).
template <class Access = stm32::flash::MmioAccess>
using BasicFlashSector7 = stm32::flash::Region<FlashSector7Policy, Access>;

/// Sector 7 of the part: `hal::stm32f4::FlashSector7 flash;` (no arguments).
using FlashSector7 = BasicFlashSector7<>;

static_assert(is_flash_region_v<FlashSector7>);

} // namespace hal::stm32f4
