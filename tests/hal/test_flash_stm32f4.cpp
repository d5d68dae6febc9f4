// The STM32F411 sector 7 region (hal/stm32f4/flash.hpp) against RM0383: the register sequence of
// a sector erase (§3.5.3) and of half-word programming (§3.5.4), and the data cache reset that
// lets memory-mapped reads see the new contents (§3.4.2, §3.8.1), on the fake flash interface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "flash_test_boards.hpp"

namespace {

using fake_flash::Log;
using Access = fake_flash::AccessTo<flash_test::F411::Fake>;

class F411Sector7 : public flash_test::OnFake<flash_test::F411> {};

TEST_F(F411Sector7, EraseIsTheSectorEraseOfSector7AtX32BetweenTheKeysAndTheLock) {
    ASSERT_TRUE(region.erase().ok());
    EXPECT_EQ(fake.log, (Log{
                            "ACR<00000303",  // DCEN off for the operation
                            "KEYR<45670123", // KEY1
                            "KEYR<CDEF89AB", // KEY2
                            "SR<000001F3",   // EOP, OPERR, WRPERR, PGAERR, PGPERR, PGSERR, RDERR
                            "CR<0000023A",   // PSIZE x32 (10), SNB 7, SER
                            "CR<0001023A",   // STRT
                            "CR<00000000",   // SER off
                            "CR<80000000",   // LOCK
                            "ACR<00001303",  // DCRST with the cache disabled
                            "ACR<00000303",  //
                            "ACR<00000703",  // DCEN back on
                        }));
    EXPECT_EQ(fake.erase_psize, 2U);
    EXPECT_EQ(fake.faults, std::vector<std::string>{});
}

TEST_F(F411Sector7, ProgramStoresHalfWordsAtX16BetweenTheKeysAndTheLock) {
    std::fill(fake.cells.begin(), fake.cells.end(), std::uint8_t{0xFF});
    const std::uint8_t bytes[4] = {0x12, 0x34, 0x56, 0x78};
    ASSERT_TRUE(region.program(0x100, bytes, 4).ok());
    EXPECT_EQ(fake.log, (Log{
                            "ACR<00000303",
                            "KEYR<45670123",
                            "KEYR<CDEF89AB",
                            "SR<000001F3",
                            "CR<00000101",    // PSIZE x16 (01), PG
                            "cell 0100<3412", // bytes 0, 1: low byte first
                            "cell 0102<7856", //
                            "CR<00000000",    // PG off
                            "CR<80000000",    // LOCK
                            "ACR<00001303",
                            "ACR<00000303",
                            "ACR<00000703",
                        }));
    EXPECT_EQ(fake.faults, std::vector<std::string>{});
}

TEST_F(F411Sector7, ReadsAfterAnEraseSeeTheErasedSectorNotTheCachedRecord) {
    EXPECT_EQ(fake.read16(fake.address() + 32), 0x5A5A); // the old record, now in the cache
    ASSERT_TRUE(region.erase().ok());
    EXPECT_EQ(fake.read16(fake.address() + 32), 0xFFFF);
    EXPECT_EQ(fake.faults, std::vector<std::string>{});
}

TEST_F(F411Sector7, ReadsAfterProgrammingSeeTheNewRecordNotTheCachedBlank) {
    ASSERT_TRUE(region.erase().ok());
    EXPECT_EQ(fake.read16(fake.address() + 64), 0xFFFF); // blank, now in the cache
    const std::uint8_t bytes[2] = {0xCD, 0xAB};
    ASSERT_TRUE(region.program(64, bytes, 2).ok());
    EXPECT_EQ(fake.read16(fake.address() + 64), 0xABCD);
}

TEST_F(F411Sector7, ADataCacheThatWasOffIsResetAndStaysOff) {
    fake.acr = 0x303;
    ASSERT_TRUE(region.erase().ok());
    EXPECT_EQ(fake.acr, 0x303U);
    EXPECT_EQ(fake.log.back(), "ACR<00000303");
    EXPECT_EQ(fake.log[fake.log.size() - 2], "ACR<00001303");
    EXPECT_EQ(fake.faults, std::vector<std::string>{});
}

TEST_F(F411Sector7, TheDefaultRegionIsSector7OfThePart) {
    const hal::stm32f4::BasicFlashSector7<Access> part; // the defaults FlashSector7 has
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(part.data()), 0x08060000U);
    EXPECT_EQ(part.size(), 128U * 1024U);
    EXPECT_EQ(hal::stm32f4::FlashSector7Policy::kPolls.erase, 100'000'000U); // 2 s at 100 MHz
    EXPECT_EQ(hal::stm32f4::FlashSector7Policy::kPolls.program, 5'000U);     // 100 us
}

} // namespace
