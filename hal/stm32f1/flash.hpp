#pragma once
// Page 63 of the STM32F103C8 "Blue Pill" (1 KB at 0x0800FC00, the last page of the 64 KB part:
// RM0008 §3.3.3, medium-density flash module organisation) as a hal/flash.hpp region: the
// application's calibration record. The linker script
// (firmware/boards/stm32f103_bluepill/stm32f103c8.ld) keeps the image out of it and asserts the
// address. Sequences in hal/stm32/flash_region.hpp; this file is the F1 part:
//   - erase: PER, FLASH_AR = the page address, then STRT (PM0075 §2.3.3 page erase). DS5319:
//     40 ms at most.
//   - program: PG, then one half-word store per unit: the FPEC programs only half-words
//     (PM0075 §2.3.2), 70 us at most each (DS5319).
//   - errors: WRPRTERR -> WriteProtected; PGERR (the cell was not erased) -> ProgramError.
//   - the HSI oscillator must be on for every write or erase (RM0008 §3.3.3): without it BSY
//     never clears. The clock setup (hal/stm32f1/clock.cpp) leaves it on; an operation checks
//     HSIRDY first and gives Timeout without touching the controller when it is off.
//   - reads: no data cache on this core's flash path; nothing to refresh.
#include <cstddef>
#include <cstdint>

#include "hal/flash.hpp"
#include "hal/stm32/flash_region.hpp"
#include "hal/stm32f1/rcc.hpp"

namespace hal::stm32f1 {

/// Flash program/erase controller registers (RM0008 §3.3: AHB, 0x40022000).
inline constexpr std::uintptr_t FLASH_INTERFACE = 0x40022000;
static_assert(FLASH_INTERFACE + stm32::flash::reg::ACR == FLASH_ACR);
inline constexpr std::uintptr_t FLASH_AR = FLASH_INTERFACE + 0x14;

// FLASH_SR and FLASH_CR (PM0075 §3.4, §3.5; RM0008 §3.3.3 points there).
inline constexpr std::uint32_t FLASH_SR_BSY = 1U << 0, FLASH_SR_PGERR = 1U << 2,
                               FLASH_SR_WRPRTERR = 1U << 4, FLASH_SR_EOP = 1U << 5;
inline constexpr std::uint32_t FLASH_CR_PG = 1U << 0, FLASH_CR_PER = 1U << 1,
                               FLASH_CR_STRT = 1U << 6, FLASH_CR_LOCK = 1U << 7;

/// The family policy of stm32::flash::Region for page 63.
struct FlashPage63Policy {
    static constexpr std::uintptr_t kInterface = FLASH_INTERFACE;
    static constexpr std::uintptr_t kAddress = 0x0800FC00;
    static constexpr std::size_t kSize = 1024U;

    static constexpr std::uint32_t kCrLock = FLASH_CR_LOCK;
    static constexpr std::uint32_t kCrProgram = FLASH_CR_PG;
    static constexpr std::uint32_t kSrBusy = FLASH_SR_BSY;
    static constexpr std::uint32_t kSrWriteProtected = FLASH_SR_WRPRTERR;
    static constexpr std::uint32_t kSrProgramError = FLASH_SR_PGERR;
    static constexpr std::uint32_t kSrSticky = FLASH_SR_EOP | kSrWriteProtected | kSrProgramError;

    /// DS5319 worst cases (page erase: 40 ms; one half-word: 70 us) at 72 MHz.
    static constexpr stm32::flash::PollLimits kPolls{
        stm32::flash::polls_covering(40'000, 72'000'000),
        stm32::flash::polls_covering(70, 72'000'000)};

    /// HSIRDY in RCC_CR (RM0008 §7.3.1).
    template <class Access> static bool ready() {
        return (Access::read(RCC_CR) & RCC_CR_HSIRDY) != 0;
    }

    template <class Access> static void start_erase() {
        Access::write(kInterface + stm32::flash::reg::CR, FLASH_CR_PER);
        Access::write(FLASH_AR, static_cast<std::uint32_t>(kAddress));
        Access::write(kInterface + stm32::flash::reg::CR, FLASH_CR_PER | FLASH_CR_STRT);
    }

    template <class Access> static std::uint32_t bypass_read_cache() { return 0; }
    template <class Access> static void refresh_read_cache(std::uint32_t /*saved*/) {}
};

/// Page 63 over any register access (host tests pass a fake controller).
template <class Access = stm32::flash::MmioAccess>
using BasicFlashPage63 = stm32::flash::Region<FlashPage63Policy, Access>;

/// Page 63 of the part: `hal::stm32f1::FlashPage63 flash;` (no arguments).
using FlashPage63 = BasicFlashPage63<>;

static_assert(is_flash_region_v<FlashPage63>);

} // namespace hal::stm32f1
