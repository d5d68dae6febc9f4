// The board's calibration workflow (firmware/app/calibration_control.hpp) over the register
// model and a RAM flash region: the gyro bias at rest and the six-position session against the
// simulator's known errors, the record saved and loaded at the next boot, the stored records
// that must be refused (none, corrupt, another sensor, other ranges), the sensor's own offset
// registers, and failing buses and flash. Float and fixed-point builds alike. (Power loss during
// a save: test_calibration_record.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "drivers/mpu6050/sim/model.hpp"
#include "firmware/app/application.hpp"
#include "firmware/app/filter_bank.hpp"
#include "hal/host/fault_bus.hpp"
#include "hal/host/sim_clock.hpp"
#include "hal/ram_flash.hpp"
#include "host_sim/lib/calibration_solve.hpp"
#include "host_sim/lib/generate.hpp"
#include "host_sim/lib/sample_stream.hpp"

#include "string_io.hpp"

namespace {

using hal::host::SimClock;
using mpu6050::sim::Model;

using firmware_test::StringSink;
using firmware_test::StringSource;

using Flash = hal::RamFlash<1024>;
using Bus = hal::host::FaultBus<Model>;

template <class T, class Region = Flash> struct Board {
    using Filters = app::FilterBank<T>;
    using App =
        app::Application<Bus, SimClock, StringSink, Filters, mpu6050::CalibrationModel<T>, Region>;
    SimClock clock;
    Model model;
    Bus bus{model};
    StringSink uart;
    App application;

    Board(Region& flash, const app::AppSettings& settings, const mpu6050::sim::ModelOptions& o)
        : model{clock, o}, application{bus, clock, uart, settings,
                                       Filters::coefficients(settings.filters)} {
        application.attach_storage(flash);
    }
    void command(const std::string& line) {
        StringSource rx{line + "\n"};
        application.poll_commands(rx);
    }
    void steps(std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            clock.advance_us(application.period_us());
            (void)application.step();
        }
    }
    [[nodiscard]] bool said(const std::string& text) const {
        return uart.bytes.find(text) != std::string::npos;
    }
};

app::AppSettings text_settings(mpu6050::AccelRange accel = mpu6050::AccelRange::G4,
                               mpu6050::GyroRange gyro = mpu6050::GyroRange::Dps500) {
    app::AppSettings s;
    s.mode = protocol::OutputMode::Text;
    s.sensor.accel_range = accel;
    s.sensor.gyro_range = gyro;
    s.baud = 0xFFFFFFFFU;
    s.divider = 1000; // replies, not samples, are what these tests read
    s.sensor.accept = mpu6050::AcceptSet::all_known();
    return s;
}

mpu6050::sim::ModelOptions chip(std::uint8_t who_am_i = 0x68) {
    mpu6050::sim::ModelOptions o;
    o.who_am_i = who_am_i;
    o.stream_accel = mpu6050::AccelRange::G4;
    o.stream_gyro = mpu6050::GyroRange::Dps500;
    return o;
}

/// Still, +z up, a gyro bias of (600, -7, 147) LSB at +-500 dps (9.16, -0.11, 2.24 deg/s).
std::vector<mpu6050::sim::ModelSample> still(std::size_t n) {
    std::vector<mpu6050::sim::ModelSample> s;
    for (std::size_t i = 0; i < n; ++i) {
        const auto j = static_cast<std::int16_t>(static_cast<int>(i % 5) - 2);
        s.push_back({j, static_cast<std::int16_t>(-j), static_cast<std::int16_t>(8192 + j), 0,
                     static_cast<std::int16_t>(600 + j), -7, 147});
    }
    return s;
}

/// The same turning slowly about z: no calibration at rest can be taken.
std::vector<mpu6050::sim::ModelSample> turning(std::size_t n) {
    auto s = still(n);
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i].gz = static_cast<std::int16_t>(i * 3);
    }
    return s;
}

double dps(std::int32_t q24) {
    return q24 / 16777216.0 * 180.0 / 3.14159265358979323846;
}

template <class T> class CalibrationOnTheBoard : public ::testing::Test {};
using Scalars = ::testing::Types<float, fusion::fixed::Q24>;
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

TYPED_TEST(CalibrationOnTheBoard, RefusesARecordOfAnotherSensorOrOtherRanges) {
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

TYPED_TEST(CalibrationOnTheBoard, RefusesACorruptRecordAndEraseLeavesNone) {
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

/// A six-position capture of the realistic sensor (gen --scenario six-position --sensor-seed).
struct SixCapture {
    imu_sim::ModelStream stream;
    double rate_hz = 0;
    double offset_g[3] = {};
    double scale[3] = {};
};

/// `gen --scenario six-position --duration D --seed SEED --sensor-seed SENSOR`: its rows, and
/// its sensor model (the true errors).
struct Generated {
    imu_sim::SampleFile file;
    imu_sim::SensorModel model;
};
Generated generate_six_position(double duration_s, std::uint64_t seed, std::uint64_t sensor_seed) {
    imu_sim::ScenarioOptions o;
    o.name = "six-position";
    o.duration_s = duration_s;
    o.seed = seed;
    o.rest_s = 10.0;
    imu_sim::SensorModelConfig sensor;
    sensor.seed = sensor_seed;
    std::string error;
    auto g = imu_sim::Generator::create(o, sensor, error);
    EXPECT_TRUE(g) << error;
    imu_sim::SampleFile file = g->header();
    imu_sim::SampleRow row{};
    while (g->next(row)) {
        file.rows.push_back(row);
    }
    return {file, g->model()};
}

SixCapture six_capture(std::uint64_t seed) {
    const Generated gen = generate_six_position(60.0, seed, 100 + seed);
    SixCapture out;
    out.stream = imu_sim::to_model_stream(gen.file);
    out.rate_hz = gen.file.sample_rate_hz;
    const auto b = gen.model.accel_offset_g();
    out.offset_g[0] = b.x;
    out.offset_g[1] = b.y;
    out.offset_g[2] = b.z;
    for (int i = 0; i < 3; ++i) {
        out.scale[i] = gen.model.accel_matrix()[i][i];
    }
    return out;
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

/// Six faces at +-4 g (8192 LSB per g), each held 2.5 s after 0.5 s of turning, with the
/// offsets `o` (LSB) and scales `k` of a known sensor; then +z up again.
std::vector<mpu6050::sim::ModelSample> six_faces(const int (&o)[3], const double (&k)[3]) {
    std::vector<mpu6050::sim::ModelSample> s;
    for (int face = 0; face < 7; ++face) {
        const int axis = face == 6 ? 2 : face / 2;
        const int sign = face == 6 || face % 2 == 0 ? 1 : -1;
        for (int n = 0; n < 600; ++n) {
            std::int16_t a[3];
            for (int i = 0; i < 3; ++i) {
                const double g = i == axis ? sign * 8192.0 * k[i] : 0.0;
                a[i] = static_cast<std::int16_t>(std::lround(g + o[i] + (n % 3) - 1));
            }
            const auto turning = static_cast<std::int16_t>(n < 100 ? 3000 : (n % 2));
            s.push_back({a[0], a[1], a[2], 0, turning, static_cast<std::int16_t>(-turning / 2), 0});
        }
    }
    return s;
}

TYPED_TEST(CalibrationOnTheBoard, ChipMovesTheOffsetsIntoTheFamilysRegisters) {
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

TYPED_TEST(CalibrationOnTheBoard, ChipWritesTheGyroOffsetRegisters) {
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

TYPED_TEST(CalibrationOnTheBoard, OffsetsInTheSensorsRegistersAreSavedAndWrittenAgainAtBoot) {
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

TYPED_TEST(CalibrationOnTheBoard, AChipWriteThatFailsChangesNothing) {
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

TYPED_TEST(CalibrationOnTheBoard, AFlashThatFailsIsReportedAndTheCalibrationKept) {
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

TYPED_TEST(CalibrationOnTheBoard, NothingIsSavedWithoutASensorOrACalibration) {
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
