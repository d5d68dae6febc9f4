// The board's calibration workflow (firmware/app/calibration_control.hpp) over the register
// model (calibration_board.hpp): the gyro bias at rest and the six-position session against the
// simulator's known errors, a host calibration taken line by line, `cal show`, and refusals
// while moving. Float and fixed-point builds alike. Storage and the sensor's registers:
// test_calibration_storage.cpp; power loss during a save: test_calibration_record.cpp.
#include <gtest/gtest.h>

#include <cstddef>
#include <string>

#include "host_sim/lib/calibration_solve.hpp"

#include "calibration_board.hpp"

namespace {

using namespace calibration_test;

template <class T> class CalibrationOnTheBoard : public ::testing::Test {};
TYPED_TEST_SUITE(CalibrationOnTheBoard, Scalars);

TYPED_TEST(CalibrationOnTheBoard, GyroBiasAtRestIsMeasuredSavedAndLoadedAtTheNextBoot) {
    Flash flash;
    {
        Board<TypeParam> b{flash, text_settings(), chip()};
        b.model.serve(still(3000));
        ASSERT_TRUE(b.application.bring_up().ok());
        EXPECT_TRUE(b.said("calibration not applied: no record")) << b.uart.bytes;
        b.command("cal 400");
        ASSERT_TRUE(b.said("ok: gyro bias mdps 9160 -107 2244")) << b.uart.bytes;
        const auto& v = b.application.calibration().values();
        EXPECT_NEAR(dps(v.gyro_offset[0]), 600.0 / 65.5, 1e-4); // PS 6.1: 65.5 LSB per deg/s
        EXPECT_NEAR(dps(v.gyro_offset[2]), 147.0 / 65.5, 1e-4);
        EXPECT_EQ(b.application.calibration().source(), app::CalibrationSource::Measured);
        b.command("cal save");
        EXPECT_TRUE(b.said("ok: calibration saved")) << b.uart.bytes;
        EXPECT_EQ(flash.erases(), 1U);
    }
    Board<TypeParam> next{flash, text_settings(), chip()};
    next.model.serve(still(3000));
    ASSERT_TRUE(next.application.bring_up().ok());
    EXPECT_TRUE(next.said("calibration loaded from flash")) << next.uart.bytes;
    EXPECT_EQ(next.application.calibration().source(), app::CalibrationSource::Flash);
    EXPECT_NEAR(dps(next.application.calibration().values().gyro_offset[0]), 600.0 / 65.5, 1e-4);
    EXPECT_EQ(flash.erases(), 1U) << "loading never writes";
    next.command("cal show");
    EXPECT_TRUE(next.said("ok: cal in use flash, sensor 0x68, +-500 dps, +-4 g"))
        << next.uart.bytes;
    // 600 LSB at 65.5 LSB per deg/s (PS 6.1), in rad/s Q7.24, within one LSB of the driver's
    // rounding.
    const double q = 600.0 / 65.5 * 3.14159265358979323846 / 180.0 * 16777216.0;
    const std::size_t at = next.uart.bytes.find("# cal go0 ");
    ASSERT_NE(at, std::string::npos) << next.uart.bytes;
    EXPECT_NEAR(std::stod(next.uart.bytes.substr(at + 10)), q, 1.0);
    EXPECT_TRUE(next.said("cal gg22 16777216")) << next.uart.bytes;
}

TYPED_TEST(CalibrationOnTheBoard, TheCalibrationIsAppliedBeforeTheFilter) {
    // With the bias removed the still sensor's heading stays put; without it, it turns at
    // 9.16 deg/s about z.
    const auto heading_after = [](bool calibrate) {
        Flash flash;
        Board<TypeParam> b{flash, text_settings(), chip()};
        b.model.serve(still(4000));
        EXPECT_TRUE(b.application.bring_up().ok());
        if (calibrate) {
            b.command("cal 400");
        }
        b.steps(1000); // 5 s
        const protocol::Sample out = b.application.filters().output(0, 0, 0);
        const double w = out.quat_q30[0] / 1073741824.0; // Q30
        const double z = out.quat_q30[3] / 1073741824.0;
        return std::abs(2.0 * std::atan2(z, w) * 180.0 / 3.14159265358979323846);
    };
    // (The robust filter learns some of the bias at rest by itself: 7.2 deg instead of 11.2.)
    EXPECT_GT(heading_after(false), 5.0);
    EXPECT_LT(heading_after(true), 0.1);
}

TYPED_TEST(CalibrationOnTheBoard, RefusesACalibrationWhileMoving) {
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.model.serve(turning(3000));
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal");
    EXPECT_TRUE(b.said("error: calibration refused: ")) << b.uart.bytes;
    EXPECT_EQ(b.application.calibration().source(), app::CalibrationSource::None);
    EXPECT_EQ(b.application.counters().command_errors, 1U);
}

TYPED_TEST(CalibrationOnTheBoard, SixPositionFindsTheSimulatorsOffsetsAndScales) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const SixCapture cap = six_capture(seed);
        Flash flash;
        app::AppSettings settings = text_settings(cap.stream.accel_range, cap.stream.gyro_range);
        settings.sensor.sample_rate_hz = static_cast<std::uint16_t>(cap.rate_hz);
        Board<TypeParam> b{flash, settings, imu_sim::model_options_for(cap.stream)};
        b.model.serve(cap.stream.samples, cap.stream.times_us);
        ASSERT_TRUE(b.application.bring_up().ok());
        b.command("cal six");
        EXPECT_TRUE(
            b.said("ok: six-position: hold each face still for 2 s; missing: +X -X +Y -Y +Z -Z"))
            << b.uart.bytes;
        b.steps(cap.stream.samples.size());
        ASSERT_TRUE(b.said("captured; missing: none")) << "seed " << seed << b.uart.bytes;
        EXPECT_FALSE(b.application.calibration().six_running());
        const auto& v = b.application.calibration().values();
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(v.accel_offset[i] / 16777216.0, cap.offset_g[i], 2e-3)
                << "seed " << seed << " axis " << i;
            // gain = 1 / scale: the product is 1 within 0.2 %.
            EXPECT_NEAR(v.accel_gain[i][i] / 16777216.0 * cap.scale[i], 1.0, 2e-3)
                << "seed " << seed << " axis " << i;
        }
    }
}

TYPED_TEST(CalibrationOnTheBoard, TakesAHostCalibrationLineByLineAndKeepsIt) {
    // imu-sim calibrate's six-position solution (cross-axis terms and gyro gain included) for
    // the simulator's sensor 42, sent as its --commands lines, then saved and loaded again.
    namespace cal = imu_sim::calibration;
    const cal::Capture capture = cal::capture_from_samples(generate_six_position(95.0, 1, 42).file);
    const auto poses = cal::detect_poses(capture);
    cal::Solution solution = cal::solve(poses, cal::Method::SixPosition);
    cal::solve_gyro_gain(capture, poses, solution);
    ASSERT_TRUE(solution.ok && solution.gyro_gain_fitted);
    const mpu6050::CalibrationQ24 want = solution.to_board();

    Flash flash;
    {
        Board<TypeParam> b{flash, text_settings(), chip()};
        b.model.serve(still(3000));
        ASSERT_TRUE(b.application.bring_up().ok());
        std::string lines = cal::board_commands(want);
        std::size_t at = 0;
        int sent = 0;
        while (at < lines.size()) {
            const std::size_t end = lines.find('\n', at);
            b.command(lines.substr(at, end - at));
            at = end + 1;
            ++sent;
        }
        EXPECT_EQ(sent, 24);
        EXPECT_EQ(b.application.counters().command_errors, 0U) << b.uart.bytes;
        EXPECT_EQ(b.application.calibration().source(), app::CalibrationSource::Set);
        b.command("cal save");
        ASSERT_TRUE(b.said("ok: calibration saved"));
    }
    Board<TypeParam> next{flash, text_settings(), chip()};
    next.model.serve(still(3000));
    ASSERT_TRUE(next.application.bring_up().ok());
    const auto& got = next.application.calibration().values();
    std::size_t differing = 0;
    for (std::size_t k = 0; k < app::kCalibrationValues; ++k) {
        differing += app::value_at(got, k) != app::value_at(want, k) ? 1U : 0U;
    }
    EXPECT_EQ(differing, 0U) << "the board holds the host's values to the bit";
    EXPECT_NE(got.gyro_gain[1][1], mpu6050::CalibrationQ24::kOne) << "a gyro gain came across";
}

TYPED_TEST(CalibrationOnTheBoard, SixPositionSaysWhichFacesAreMissingAndCanBeStopped) {
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.model.serve(still(3000));
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal six");
    b.steps(1000);
    EXPECT_TRUE(b.said("six-position: +Z captured; missing: +X -X +Y -Y -Z")) << b.uart.bytes;
    EXPECT_TRUE(b.application.calibration().six_running());
    b.command("cal stop");
    EXPECT_TRUE(b.said("ok: six-position stopped, calibration unchanged"));
    EXPECT_FALSE(b.application.calibration().six_running());
    b.command("cal stop");
    EXPECT_TRUE(b.said("error: no six-position session running"));
}

TYPED_TEST(CalibrationOnTheBoard, ARefusedCalibrationKeepsTheTimeLine) {
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.model.serve(turning(3000));
    ASSERT_TRUE(b.application.bring_up().ok());
    b.steps(10);
    b.command("cal");
    ASSERT_TRUE(b.said("error: calibration refused"));
    b.steps(10);
    EXPECT_EQ(b.application.counters().missed, 0U) << "the held loop is not counted as lost";
}

TYPED_TEST(CalibrationOnTheBoard, ShowGivesEveryValueOfAFullCalibration) {
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.model.serve(still(3000));
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal ag22 -16777215");
    b.command("cal ag21 -1234567");
    b.command("cal gg12 1048576");
    b.command("cal show");
    EXPECT_TRUE(b.said("cal ag21 -1234567\r\n")) << b.uart.bytes;
    EXPECT_TRUE(b.said("cal ag22 -16777215\r\n")) << b.uart.bytes;
    EXPECT_TRUE(b.said("cal gg12 1048576\r\n")) << b.uart.bytes;
    EXPECT_TRUE(b.said("cal gg22 16777216\r\n")) << b.uart.bytes;
    // Every value, one line each: copied back, they give the same calibration.
    std::size_t lines = 0;
    for (std::size_t at = 0; (at = b.uart.bytes.find("# cal ", at)) != std::string::npos; ++at) {
        ++lines;
    }
    EXPECT_EQ(lines, 24U);
    EXPECT_TRUE(b.said("ok: cal in use set")) << b.uart.bytes;
}

TYPED_TEST(CalibrationOnTheBoard, SixPositionIgnoresATiltedFace) {
    // +Z held 20 degrees off vertical: still, |a| = 1 g, z reads 0.94 g, but 0.34 g across.
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    std::vector<mpu6050::sim::ModelSample> tilted(1000, {2802, 0, 7698, 0, 0, 0, 0});
    b.model.serve(tilted);
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal six");
    b.steps(900);
    EXPECT_FALSE(b.said("+Z captured")) << b.uart.bytes;
}

TEST(CalibrationSession, IsTheOneDocsCalibrationMdShows) {
    // docs/calibration.md, "On the board": the fixed-point application over the simulator's
    // sensor 42 (six-position, 40 s, motion seed 1): `cal`, then `cal six` to the end.
    const imu_sim::ModelStream stream =
        imu_sim::to_model_stream(generate_six_position(40.0, 1, 42).file);
    Flash flash;
    app::AppSettings s = text_settings(stream.accel_range, stream.gyro_range);
    s.divider = 100000;
    Board<fusion::fixed::Q24> b{flash, s, imu_sim::model_options_for(stream)};
    b.model.serve(stream.samples, stream.times_us);
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal");
    b.command("cal six");
    b.steps(stream.samples.size() - 400);
    b.command("cal save");
    for (const char* line :
         {"# ok: gyro bias mdps 145 1182 574\r\n", "# six-position: -Y captured; missing: -Z\r\n",
          "# cal: accel offset ug -11886 -36623 -16157 gain ppm 1001312 1020901 989122\r\n",
          "# ok: calibration saved\r\n"}) {
        EXPECT_TRUE(b.said(line)) << line << b.uart.bytes;
    }
}

} // namespace
