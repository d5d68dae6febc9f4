// The STM32F103 page 63 region (hal/stm32f1/flash.hpp) against PM0075: the register sequence of
// a page erase (§2.3.3) and of half-word programming (§2.3.2), and the HSI that every write or
// erase needs (RM0008 §3.3.3), on the fake FPEC.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "flash_test_boards.hpp"

namespace {

using fake_flash::Log;
using Access = fake_flash::AccessTo<flash_test::F103::Fake>;

class F103Page63 : public flash_test::OnFake<flash_test::F103> {};

TEST_F(F103Page63, EraseIsThePageEraseOfPage63BetweenTheKeysAndTheLock) {
    ASSERT_TRUE(region.erase().ok());
    EXPECT_EQ(fake.log, (Log{
                            "KEYR<45670123", // KEY1
                            "KEYR<CDEF89AB", // KEY2
                            "SR<00000034",   // EOP, WRPRTERR, PGERR
                            "CR<00000002",   // PER
                            "AR<0800FC00",   // the page
                            "CR<00000042",   // STRT
                            "CR<00000000",   // PER off
                            "CR<00000080",   // LOCK
                        }));
    EXPECT_EQ(fake.faults, std::vector<std::string>{});
}

TEST_F(F103Page63, ProgramStoresOneHalfWordAtATimeUnderPg) {
    std::fill(fake.cells.begin(), fake.cells.end(), std::uint8_t{0xFF});
    const std::uint8_t bytes[4] = {0x12, 0x34, 0x56, 0x78};
    ASSERT_TRUE(region.program(0x3FC, bytes, 4).ok());
    EXPECT_EQ(fake.log, (Log{
                            "KEYR<45670123", "KEYR<CDEF89AB", "SR<00000034",
                            "CR<00000001",    // PG
                            "cell 03FC<3412", // bytes 0, 1: low byte first
                            "cell 03FE<7856", // the last half-word of the page
                            "CR<00000000",    // PG off
                            "CR<00000080",    // LOCK
                        }));
    EXPECT_EQ(fake.faults, std::vector<std::string>{});
}

TEST_F(F103Page63, AStoppedHsiTimesOutBeforeTheControllerIsTouched) {
    fake.hsi_on = false;
    const std::uint8_t bytes[2] = {0, 0};
    std::fill(fake.cells.begin(), fake.cells.end(), std::uint8_t{0xFF});
    for (const hal::FlashStatus s : {region.erase(), region.program(0, bytes, 2)}) {
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error(), hal::FlashError::Timeout);
    }
    EXPECT_EQ(fake.log, Log{});
    EXPECT_TRUE(fake.locked);
}

TEST_F(F103Page63, TheDefaultRegionIsPage63OfThePart) {
    const hal::stm32f1::BasicFlashPage63<Access> part; // the defaults FlashPage63 has
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(part.data()), 0x0800FC00U);
    EXPECT_EQ(part.size(), 1024U);
    EXPECT_EQ(hal::stm32f1::FlashPage63Policy::kPolls.erase, 1'440'000U); // 40 ms at 72 MHz
    EXPECT_EQ(hal::stm32f1::FlashPage63Policy::kPolls.program, 2'520U);   // 70 us
}

} // namespace
