// The flash regions of both boards (hal/stm32f4/flash.hpp sector 7, hal/stm32f1/flash.hpp page
// 63) against the rules of hal/flash.hpp, on the fake controllers of fake_flash_controller.hpp:
// a round trip, range checks before any register access, bounded waits, NOR refusals, the lock,
// the read-back checks and the mapping of every error flag. The register sequences of each
// family are in test_flash_stm32f4.cpp and test_flash_stm32f1.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "flash_test_boards.hpp"

namespace {

using flash_test::kPolls;
using hal::FlashError;

template <class Board> class FlashRegion : public flash_test::OnFake<Board> {};

using Boards = ::testing::Types<flash_test::F411, flash_test::F103>;
TYPED_TEST_SUITE(FlashRegion, Boards);

TYPED_TEST(FlashRegion, ErasesProgramsAndReadsBackThroughData) {
    ASSERT_TRUE(this->region.erase().ok());
    const std::uint8_t* bytes = this->region.data();
    EXPECT_TRUE(std::all_of(bytes, bytes + this->region.size(), [](auto b) { return b == 0xFF; }));

    std::vector<std::uint8_t> record(40);
    for (std::size_t i = 0; i < record.size(); ++i) {
        record[i] = static_cast<std::uint8_t>(0xA0 + i);
    }
    ASSERT_TRUE(this->region.program(64, record.data(), record.size()).ok());
    const std::uint8_t tail[2] = {0x00, 0x7F};
    ASSERT_TRUE(this->region.program(this->region.size() - 2, tail, 2).ok());

    EXPECT_TRUE(std::equal(record.begin(), record.end(), bytes + 64));
    EXPECT_EQ(bytes[63], 0xFF);
    EXPECT_EQ(bytes[104], 0xFF);
    EXPECT_EQ(bytes[this->region.size() - 2], 0x00);
    EXPECT_EQ(bytes[this->region.size() - 1], 0x7F);
    EXPECT_TRUE(this->fake.locked);
    EXPECT_EQ(this->fake.faults, std::vector<std::string>{});
}

TYPED_TEST(FlashRegion, MisalignedOrOutOfRangeCallsNeverReachTheController) {
    const std::uint8_t bytes[4] = {1, 2, 3, 4};
    const std::size_t size = this->region.size();
    for (const auto& [offset, n] : {std::pair<std::size_t, std::size_t>{1, 2},
                                    {0, 3},
                                    {size, 2},
                                    {size - 2, 4},
                                    {static_cast<std::size_t>(-2), 4}}) {
        const hal::FlashStatus s = this->region.program(offset, bytes, n);
        ASSERT_FALSE(s.ok()) << offset << " + " << n;
        EXPECT_EQ(s.error(), FlashError::OutOfRange) << offset << " + " << n;
    }
    EXPECT_EQ(this->fake.log, fake_flash::Log{});
    EXPECT_EQ(this->fake.status_reads, 0U);
}

TYPED_TEST(FlashRegion, NothingToProgramTouchesNothing) {
    EXPECT_TRUE(this->region.program(0, nullptr, 0).ok());
    EXPECT_EQ(this->fake.log, fake_flash::Log{});
}

TYPED_TEST(FlashRegion, ACellThatIsNotErasedIsRefusedBeforeAnyStore) {
    this->blank();
    const std::uint8_t first[4] = {0x34, 0x12, 0xFF, 0xFF};
    ASSERT_TRUE(this->region.program(0, first, 4).ok());
    this->fake.log.clear();

    const std::uint8_t again[4] = {0x00, 0x00, 0x00, 0x00}; // cell 0 programmed, cell 2 blank
    const hal::FlashStatus s = this->region.program(0, again, 4);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), FlashError::ProgramError);
    EXPECT_EQ(this->fake.log, fake_flash::Log{});
    EXPECT_EQ(this->fake.cell(0), 0x1234);
    EXPECT_EQ(this->fake.cell(2), 0xFFFF);
}

TYPED_TEST(FlashRegion, EraseWhoseBusyNeverClearsTimesOutWithinTheBound) {
    this->fake.stuck_busy = true;
    const hal::FlashStatus s = this->region.erase();
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), FlashError::Timeout);
    EXPECT_LE(this->fake.status_reads, 1U + kPolls.erase);
    EXPECT_GE(this->fake.status_reads, kPolls.erase);
    EXPECT_EQ(this->fake.faults, std::vector<std::string>{}); // FLASH_CR left alone while BSY
}

TYPED_TEST(FlashRegion, ProgramWhoseBusyNeverClearsTimesOutWithinTheBound) {
    this->blank();
    this->fake.stuck_busy = true;
    const std::uint8_t bytes[6] = {1, 2, 3, 4, 5, 6};
    const hal::FlashStatus s = this->region.program(0, bytes, 6);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), FlashError::Timeout);
    EXPECT_LE(this->fake.status_reads, 1U + kPolls.program);
    EXPECT_EQ(this->fake.stores(), 1U);
    EXPECT_EQ(this->fake.faults, std::vector<std::string>{});
}

TYPED_TEST(FlashRegion, AnEarlierOperationIsWaitedForBeforeTheKeys) {
    this->fake.busy_with_earlier_operation(20);
    ASSERT_TRUE(this->region.erase().ok());
    EXPECT_EQ(this->fake.faults, std::vector<std::string>{}); // no register written while BSY
}

TYPED_TEST(FlashRegion, ALockThatStaysAfterTheKeysIsLocked) {
    this->fake.locked_until_reset = true;
    const std::uint8_t bytes[2] = {0, 0};
    this->blank();
    for (const hal::FlashStatus s : {this->region.erase(), this->region.program(0, bytes, 2)}) {
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error(), FlashError::Locked);
    }
    EXPECT_EQ(this->writes_to("KEYR"), 4U);
    EXPECT_EQ(this->writes_to("CR"), 0U);
    EXPECT_EQ(this->fake.stores(), 0U);
}

TYPED_TEST(FlashRegion, AnUnlockedControllerGetsNoKeysAndEndsLocked) {
    this->fake.locked = false;
    ASSERT_TRUE(this->region.erase().ok());
    EXPECT_EQ(this->writes_to("KEYR"), 0U);
    EXPECT_TRUE(this->fake.locked);
}

TYPED_TEST(FlashRegion, AnEraseThatLeavesAByteProgrammedFailsVerify) {
    this->fake.weak_byte = this->region.size() - 3;
    const hal::FlashStatus s = this->region.erase();
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), FlashError::Verify);
    EXPECT_TRUE(this->fake.locked);
}

TYPED_TEST(FlashRegion, AHalfWordThatReadsBackDifferentFailsVerifyAndStopsThere) {
    this->blank();
    this->fake.corrupt_next_program = true;
    const std::uint8_t bytes[6] = {1, 2, 3, 4, 5, 6};
    const hal::FlashStatus s = this->region.program(0, bytes, 6);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), FlashError::Verify);
    EXPECT_EQ(this->fake.stores(), 1U);
    EXPECT_TRUE(this->fake.locked);
}

TYPED_TEST(FlashRegion, AWriteProtectedUnitKeepsItsContents) {
    this->fake.write_protected = true;
    hal::FlashStatus s = this->region.erase();
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), FlashError::WriteProtected);
    EXPECT_EQ(this->fake.cell(0), 0x5A5A);

    this->blank();
    const std::uint8_t bytes[2] = {0x11, 0x22};
    s = this->region.program(0, bytes, 2);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), FlashError::WriteProtected);
    EXPECT_EQ(this->fake.cell(0), 0xFFFF);
    EXPECT_TRUE(this->fake.locked);
}

TYPED_TEST(FlashRegion, EveryErrorFlagMapsToItsFlashErrorAndIsClearedBeforeTheNext) {
    for (const auto& [flag, expected] : TypeParam::kFlags) {
        this->fake.fail_next_with = flag;
        hal::FlashStatus s = this->region.erase();
        ASSERT_FALSE(s.ok()) << std::hex << flag;
        EXPECT_EQ(s.error(), expected) << std::hex << flag;
        EXPECT_TRUE(this->fake.locked);

        this->blank();
        const std::size_t stores = this->fake.stores();
        this->fake.fail_next_with = flag;
        const std::uint8_t bytes[6] = {1, 2, 3, 4, 5, 6};
        s = this->region.program(0, bytes, 6);
        ASSERT_FALSE(s.ok()) << std::hex << flag;
        EXPECT_EQ(s.error(), expected) << std::hex << flag;
        EXPECT_EQ(this->fake.stores(), stores + 1) << "stops at the refused half-word";
        EXPECT_TRUE(this->fake.locked);
    }
    EXPECT_TRUE(this->region.erase().ok()); // the sticky flags were cleared first
    EXPECT_EQ(this->fake.faults, std::vector<std::string>{});
}

} // namespace
