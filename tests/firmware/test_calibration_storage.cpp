// The board's calibration kept (firmware/app/calibration_control.hpp, calibration_record.hpp):
// the stored records that must be refused (corrupt, another sensor, other ranges), the sensor's
// own offset registers (`cal chip`, kept in the record, written again after a reset), and
// failing buses and flash. Float and fixed-point builds alike.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "calibration_board.hpp"

namespace {

using namespace calibration_test;

template <class T> class CalibrationStorage : public ::testing::Test {};
TYPED_TEST_SUITE(CalibrationStorage, Scalars);

TYPED_TEST(CalibrationStorage, RefusesARecordOfAnotherSensorOrOtherRanges) {
    Flash flash;
    {
        Board<TypeParam> b{flash, text_settings(), chip(0x68)};
        b.model.serve(still(3000));
        ASSERT_TRUE(b.application.bring_up().ok());
        b.command("cal");
        b.command("cal save");
        ASSERT_TRUE(b.said("ok: calibration saved"));
    }
    Board<TypeParam> clone{flash, text_settings(), chip(0x70)};
    clone.model.serve(still(3000));
    ASSERT_TRUE(clone.application.bring_up().ok());
    EXPECT_TRUE(clone.said("calibration not applied: record of another sensor"))
        << clone.uart.bytes;
    EXPECT_EQ(clone.application.calibration().source(), app::CalibrationSource::None);

    Board<TypeParam> ranges{flash, text_settings(mpu6050::AccelRange::G8), chip(0x68)};
    ranges.model.serve(still(3000));
    ASSERT_TRUE(ranges.application.bring_up().ok());
    EXPECT_TRUE(ranges.said("calibration not applied: record measured at other full-scale ranges"))
        << ranges.uart.bytes;
}

TYPED_TEST(CalibrationStorage, RefusesACorruptRecordAndEraseLeavesNone) {
    struct Corruptible : Flash {
        void flip(std::size_t i) { cells_[i] ^= 0x10U; }
    } flash;
    {
        Board<TypeParam> b{flash, text_settings(), chip()};
        b.model.serve(still(3000));
        ASSERT_TRUE(b.application.bring_up().ok());
        b.command("cal");
        b.command("cal save");
    }
    flash.flip(40); // a value byte
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.model.serve(still(3000));
    ASSERT_TRUE(b.application.bring_up().ok());
    EXPECT_TRUE(b.said("calibration not applied: record CRC mismatch")) << b.uart.bytes;
    b.command("cal erase");
    EXPECT_TRUE(b.said("ok: calibration erased, none in use"));
    EXPECT_EQ(app::load_record(flash).error(), app::RecordError::Empty);
}

TYPED_TEST(CalibrationStorage, ChipMovesTheOffsetsIntoTheFamilysRegisters) {
    const int o[3] = {100, -200, 300}; // 12.2, -24.4, 36.6 mg
    const double k[3] = {1.01, 0.99, 1.02};
    for (const std::uint8_t who : {std::uint8_t{0x68}, std::uint8_t{0x70}}) {
        Flash flash;
        Board<TypeParam> b{flash, text_settings(), chip(who)};
        b.model.serve(six_faces(o, k));
        ASSERT_TRUE(b.application.bring_up().ok());
        b.command("cal six");
        b.steps(6 * 600);
        ASSERT_TRUE(b.said("captured; missing: none")) << b.uart.bytes;
        const auto& v = b.application.calibration().values();
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(v.accel_offset[i] / 16777216.0, o[i] / 8192.0, 2e-4) << i;
            EXPECT_NEAR(v.accel_gain[i][i] / 16777216.0, 1.0 / k[i], 1e-4) << i;
        }
        b.command("cal chip");
        ASSERT_TRUE(b.said("ok: offsets in the sensor's registers")) << b.uart.bytes;
        EXPECT_EQ(b.application.calibration().values().accel_offset[2], 0);
        // The family's registers moved by -offset in +-16 g LSB (2048 per g, bit 0 kept); the
        // other family's addresses untouched.
        const std::uint8_t base = who == 0x68 ? 0x06 : 0x77;
        const std::uint8_t step = who == 0x68 ? 2 : 3;
        const std::uint8_t other = who == 0x68 ? 0x77 : 0x06;
        const std::int16_t factory[3] = {0x1001, 0x1101, 0x1201};
        for (int i = 0; i < 3; ++i) {
            const auto a = static_cast<std::uint8_t>(base + step * i);
            const auto trim = static_cast<std::int16_t>(
                b.model.reg(a) << 8 | b.model.reg(static_cast<std::uint8_t>(a + 1)));
            EXPECT_EQ(trim & 1, 1) << "bit 0 kept";
            EXPECT_NEAR(trim - factory[i], -o[i] / 4.0, 1.0) << "axis " << i; // 8192 -> 2048
            EXPECT_EQ(b.model.reg(static_cast<std::uint8_t>(other + step * i)), 0) << i;
        }
        // The sensor itself now reads without the offset: +z up reads k_z g and 0 across.
        b.steps(200);
        double sum[3] = {};
        for (int n = 0; n < 100; ++n) {
            b.steps(1);
            for (int i = 0; i < 3; ++i) {
                sum[i] += b.application.last_sample().raw.accel[i];
            }
        }
        // Within the registers' 0.98 mg step: 0.49 mg = 4 LSB at +-4 g, plus the noise.
        EXPECT_NEAR(sum[0] / 100, 0.0, 4.5) << "x offset removed by the chip";
        EXPECT_NEAR(sum[1] / 100, 0.0, 4.5);
        EXPECT_NEAR(sum[2] / 100, 8192.0 * k[2], 4.5);
    }
}

TYPED_TEST(CalibrationStorage, ChipWritesTheGyroOffsetRegisters) {
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.model.serve(still(4000));
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal 400");
    b.command("cal chip");
    ASSERT_TRUE(b.said("ok: offsets in the sensor's registers")) << b.uart.bytes;
    // 600 LSB at 65.5 LSB per deg/s = 9.16 deg/s -> -300 units at 32.8 LSB per deg/s.
    const auto x = static_cast<std::int16_t>(b.model.reg(0x13) << 8 | b.model.reg(0x14));
    EXPECT_EQ(x, -300);
    double sum = 0;
    for (int n = 0; n < 100; ++n) {
        b.steps(1);
        sum += b.application.last_sample().raw.gyro[0];
    }
    EXPECT_NEAR(sum / 100, 0.0, 1.5) << "the sensor reads without its bias";
    EXPECT_EQ(b.application.calibration().values().gyro_offset[0], 0);
}

TYPED_TEST(CalibrationStorage, OffsetsInTheSensorsRegistersAreSavedAndWrittenAgainAtBoot) {
    const int o[3] = {100, -200, 300};
    const double k[3] = {1.01, 0.99, 1.02};
    Flash flash;
    const auto x_trim = [](Model& m) {
        return static_cast<std::int16_t>(m.reg(0x06) << 8 | m.reg(0x07));
    };
    std::int16_t moved = 0;
    {
        Board<TypeParam> b{flash, text_settings(), chip()};
        auto faces = six_faces(o, k);
        const auto more = still(2000);
        faces.insert(faces.end(), more.begin(), more.end());
        b.model.serve(faces);
        ASSERT_TRUE(b.application.bring_up().ok());
        b.command("cal six");
        b.steps(7 * 600); // the six faces, then +z again
        b.command("cal");
        b.command("cal chip");
        ASSERT_TRUE(b.said("ok: offsets in the sensor's registers")) << b.uart.bytes;
        moved = x_trim(b.model);
        EXPECT_NE(moved, 0x1001);
        b.command("cal save");
        ASSERT_TRUE(b.said("ok: calibration saved")) << b.uart.bytes;
    }
    // Power cycle: the part is back at its factory trim and zero gyro offsets.
    Board<TypeParam> next{flash, text_settings(), chip()};
    next.model.serve(still(2000));
    EXPECT_EQ(x_trim(next.model), 0x1001);
    ASSERT_TRUE(next.application.bring_up().ok());
    EXPECT_TRUE(next.said("calibration loaded from flash")) << next.uart.bytes;
    EXPECT_EQ(x_trim(next.model), moved) << "the record put the change back";
    EXPECT_EQ(static_cast<std::int16_t>(next.model.reg(0x13) << 8 | next.model.reg(0x14)), -300);
    // A silent reset of the sensor: the driver writes the gyro's again, the application the
    // accelerometer's (after the sample that brings it back).
    next.model.brown_out();
    next.steps(20);
    EXPECT_EQ(x_trim(next.model), moved);
    EXPECT_GE(next.application.health().reinits, 1U);
    next.command("cal erase");
    EXPECT_TRUE(next.said("ok: calibration erased, none in use")) << next.uart.bytes;
    EXPECT_EQ(x_trim(next.model), 0x1001) << "factory trim back";
    EXPECT_EQ(next.model.reg(0x13), 0);
}

TYPED_TEST(CalibrationStorage, AChipWriteThatFailsChangesNothing) {
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.model.serve(still(4000));
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal 400");
    const std::int32_t before = b.application.calibration().values().gyro_offset[0];
    // The gyro burst write of `cal chip` is the next transaction: refused by the device.
    b.bus.add({hal::host::BusFault::Kind::DataNack, b.bus.transactions(), 1});
    b.command("cal chip");
    EXPECT_TRUE(b.said("error: offset registers not written: ")) << b.uart.bytes;
    EXPECT_EQ(b.application.calibration().values().gyro_offset[0], before) << "still corrected";
    EXPECT_EQ(b.model.reg(0x13), 0);
    EXPECT_EQ(b.application.counters().command_errors, 1U);
}

TYPED_TEST(CalibrationStorage, AFlashThatFailsIsReportedAndTheCalibrationKept) {
    struct Refusing : Flash {
        hal::FlashStatus erase() { return hal::Err{hal::FlashError::WriteProtected}; }
    } flash;
    Board<TypeParam, Refusing> b{flash, text_settings(), chip()};
    b.model.serve(still(3000));
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal");
    b.command("cal save");
    EXPECT_TRUE(b.said("error: flash: write_protected")) << b.uart.bytes;
    b.command("cal erase");
    EXPECT_EQ(b.application.calibration().source(), app::CalibrationSource::Measured)
        << "a failed erase leaves the calibration in use";
    EXPECT_EQ(b.application.counters().command_errors, 2U);
}

TYPED_TEST(CalibrationStorage, NothingIsSavedWithoutASensorOrACalibration) {
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.command("cal save"); // before any bring-up
    EXPECT_TRUE(b.said("error: sensor not ready: nothing saved")) << b.uart.bytes;
    b.model.serve(still(3000));
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal save");
    EXPECT_TRUE(b.said("error: nothing to save")) << b.uart.bytes;
    EXPECT_EQ(flash.erases(), 0U);
}

} // namespace
