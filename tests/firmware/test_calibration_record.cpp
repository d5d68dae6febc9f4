// The calibration record (firmware/app/calibration_record.hpp): its byte layout, the round
// trip, every refusal, and power loss at every point of a save on a flash model with the
// controllers' rules (hal/ram_flash.hpp): the region then holds the new record, the old one, or
// something that is refused, never a record with other values.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "firmware/app/calibration_record.hpp"
#include "hal/ram_flash.hpp"

namespace {

using app::RecordError;

app::CalibrationRecord example(std::int32_t seed) {
    app::CalibrationRecord r;
    r.who_am_i = 0x68;
    r.gyro_range = mpu6050::GyroRange::Dps500;
    r.accel_range = mpu6050::AccelRange::G4;
    std::int32_t k = seed;
    for (std::size_t i = 0; i < app::kCalibrationValues; ++i, ++k) {
        app::value_at(r.values, i) = k * 7919 - 40000;
    }
    return r;
}

bool same(const app::CalibrationRecord& a, const app::CalibrationRecord& b) {
    std::uint8_t x[app::kRecordBytes];
    std::uint8_t y[app::kRecordBytes];
    app::encode_record(a, x);
    app::encode_record(b, y);
    return std::memcmp(x, y, sizeof x) == 0;
}

TEST(CalibrationRecord, HasTheDocumentedLayout) {
    app::CalibrationRecord r = example(1);
    r.values.accel_offset[0] = 0x12345678;
    r.chip_gyro[1] = -300;
    r.chip_accel_delta[2] = 0x0102;
    std::uint8_t b[app::kRecordBytes];
    app::encode_record(r, b);
    EXPECT_EQ(std::memcmp(b, "MCAL", 4), 0);
    EXPECT_EQ(b[4], 1); // version, little-endian
    EXPECT_EQ(b[5], 0);
    EXPECT_EQ(b[6], 124); // length
    EXPECT_EQ(b[8], 0x68);
    EXPECT_EQ(b[9], 1);  // FS_SEL of +-500 dps
    EXPECT_EQ(b[10], 1); // AFS_SEL of +-4 g
    EXPECT_EQ(b[12], 0x78);
    EXPECT_EQ(b[15], 0x12);
    EXPECT_EQ(b[110] | b[111] << 8, 0x10000 - 300); // gyro register y, int16 little-endian
    EXPECT_EQ(b[118], 0x02);                        // accel register z's change
    EXPECT_EQ(b[119], 0x01);
    // CRC-16/CCITT-FALSE over bytes 4..119, computed here bit by bit (poly 0x1021, init 0xFFFF).
    std::uint16_t crc = 0xFFFF;
    for (std::size_t i = 4; i < 120; ++i) {
        crc = static_cast<std::uint16_t>(crc ^ (b[i] << 8));
        for (int bit = 0; bit < 8; ++bit) {
            crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
        }
    }
    EXPECT_EQ(b[120] | b[121] << 8, crc);
    EXPECT_EQ(b[122] | b[123], 0);
    const auto back = app::decode_record(b);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value().chip_gyro[1], -300);
    EXPECT_EQ(back.value().chip_accel_delta[2], 0x0102);
}

TEST(CalibrationRecord, RoundTripsThroughAFlashRegion) {
    hal::RamFlash<1024> flash;
    EXPECT_EQ(app::load_record(flash).error(), RecordError::Empty);
    const app::CalibrationRecord r = example(3);
    ASSERT_TRUE(app::save_record(flash, r).ok());
    const auto loaded = app::load_record(flash);
    ASSERT_TRUE(loaded.ok());
    EXPECT_TRUE(same(loaded.value(), r));
    // A second save over the first: erased first (programming over programmed cells fails).
    ASSERT_TRUE(app::save_record(flash, example(9)).ok());
    EXPECT_TRUE(same(app::load_record(flash).value(), example(9)));
    EXPECT_EQ(flash.erases(), 2U);
}

TEST(CalibrationRecord, RefusesEveryDamagedRecord) {
    std::uint8_t good[app::kRecordBytes];
    app::encode_record(example(5), good);
    const auto decode_with = [&good](std::size_t at, std::uint8_t value) {
        std::uint8_t b[app::kRecordBytes];
        std::memcpy(b, good, sizeof b);
        b[at] = value;
        return app::decode_record(b);
    };
    EXPECT_EQ(decode_with(4, 2).error(), RecordError::Version);
    EXPECT_EQ(decode_with(6, 100).error(), RecordError::Version);
    EXPECT_EQ(decode_with(0, 'X').error(), RecordError::NotARecord);
    EXPECT_EQ(decode_with(123, 1).error(), RecordError::NotARecord) << "reserved bytes set";
    // Every single-bit flip in the CRC-covered bytes is caught.
    for (std::size_t i = 8; i < app::kRecordCrcOffset + 2; ++i) {
        for (int bit = 0; bit < 8; ++bit) {
            const auto r = decode_with(i, static_cast<std::uint8_t>(good[i] ^ (1U << bit)));
            ASSERT_FALSE(r.ok()) << "byte " << i << " bit " << bit;
            EXPECT_EQ(r.error(), RecordError::Crc) << "byte " << i << " bit " << bit;
        }
    }
    std::uint8_t erased[app::kRecordBytes];
    std::memset(erased, 0xFF, sizeof erased);
    EXPECT_EQ(app::decode_record(erased).error(), RecordError::Empty);
}

TEST(CalibrationRecord, IsCheckedAgainstTheSensor) {
    const auto r = hal::Result<app::CalibrationRecord, RecordError>{example(1)};
    using mpu6050::AccelRange;
    using mpu6050::GyroRange;
    EXPECT_TRUE(app::matching_record(r, 0x68, GyroRange::Dps500, AccelRange::G4).ok());
    EXPECT_EQ(app::matching_record(r, 0x70, GyroRange::Dps500, AccelRange::G4).error(),
              RecordError::OtherSensor);
    EXPECT_EQ(app::matching_record(r, 0x68, GyroRange::Dps2000, AccelRange::G4).error(),
              RecordError::OtherRanges);
    EXPECT_EQ(app::matching_record(r, 0x68, GyroRange::Dps500, AccelRange::G16).error(),
              RecordError::OtherRanges);
}

/// The RAM model with the power cut after `budget` half-word programs, or after `erase_bytes`
/// bytes of an erase (a cut erase leaves the rest of the old contents).
class PowerCutFlash : public hal::RamFlash<1024> {
  public:
    std::size_t budget = SIZE_MAX;
    std::size_t erase_bytes = SIZE_MAX;
    bool cut = false;

    hal::FlashStatus erase() {
        if (erase_bytes < size()) {
            for (std::size_t i = 0; i < erase_bytes; ++i) {
                cells_[i] = 0xFF;
            }
            cut = true;
            return hal::Err{hal::FlashError::Timeout}; // nothing after this runs
        }
        return RamFlash::erase();
    }
    hal::FlashStatus program(std::size_t offset, const std::uint8_t* bytes, std::size_t n) {
        for (std::size_t i = 0; i < n; i += 2) {
            if (budget == 0) {
                cut = true;
                return hal::Err{hal::FlashError::Timeout};
            }
            --budget;
            if (const auto s = RamFlash::program(offset + i, bytes + i, 2); !s.ok()) {
                return s;
            }
        }
        return {};
    }
};

TEST(CalibrationRecord, APowerLossDuringASaveNeverLeavesAWrongRecord) {
    const app::CalibrationRecord old_record = example(1);
    const app::CalibrationRecord new_record = example(2);
    int refused = 0;
    int complete = 0;
    for (std::size_t k = 0; k <= app::kRecordBytes / 2; ++k) {
        PowerCutFlash flash;
        ASSERT_TRUE(app::save_record(flash, old_record).ok());
        flash.budget = k;
        (void)app::save_record(flash, new_record);
        const auto loaded = app::load_record(flash);
        if (loaded.ok()) {
            EXPECT_TRUE(same(loaded.value(), new_record)) << "cut after " << k << " half-words";
            EXPECT_EQ(k, app::kRecordBytes / 2) << "complete only when every half-word was written";
            ++complete;
        } else {
            // Erased, then the body without its mark: no record or an interrupted one.
            EXPECT_TRUE(loaded.error() == RecordError::Empty ||
                        loaded.error() == RecordError::Incomplete)
                << "cut after " << k << ": " << app::to_string(loaded.error());
            EXPECT_EQ(loaded.error() == RecordError::Empty, k == 0) << k;
            ++refused;
        }
    }
    EXPECT_EQ(complete, 1);
    EXPECT_EQ(refused, static_cast<int>(app::kRecordBytes / 2));
}

TEST(CalibrationRecord, APowerLossDuringTheEraseLeavesTheOldRecordOrNone) {
    const app::CalibrationRecord old_record = example(1);
    for (std::size_t m = 0; m <= app::kRecordBytes; ++m) {
        PowerCutFlash flash;
        ASSERT_TRUE(app::save_record(flash, old_record).ok());
        flash.erase_bytes = m;
        (void)app::save_record(flash, example(2));
        ASSERT_TRUE(flash.cut);
        const auto loaded = app::load_record(flash);
        if (loaded.ok()) {
            EXPECT_TRUE(same(loaded.value(), old_record)) << m;
            EXPECT_EQ(m, 0U) << "the old record survives only an erase that never started";
        }
    }
}

TEST(RamFlash, KeepsTheControllersRules) {
    hal::RamFlash<64> flash;
    const std::uint8_t two[2] = {0x12, 0x34};
    EXPECT_EQ(flash.program(1, two, 2).error(), hal::FlashError::OutOfRange) << "odd offset";
    EXPECT_EQ(flash.program(0, two, 1).error(), hal::FlashError::OutOfRange) << "odd length";
    EXPECT_EQ(flash.program(64, two, 2).error(), hal::FlashError::OutOfRange) << "past the end";
    ASSERT_TRUE(flash.program(0, two, 2).ok());
    EXPECT_EQ(flash.program(0, two, 2).error(), hal::FlashError::ProgramError)
        << "a programmed cell needs an erase first";
    ASSERT_TRUE(flash.erase().ok());
    EXPECT_EQ(flash.data()[0], 0xFF);
    EXPECT_TRUE(flash.program(0, two, 2).ok());
}

} // namespace
