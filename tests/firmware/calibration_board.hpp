#pragma once
// The board application on the host for the calibration tests (test_calibration_control.cpp,
// test_calibration_storage.cpp): the register model behind a fault bus, a RAM flash region, a
// string UART, and the sample streams they serve (still, turning, six faces, the simulator's
// six-position capture with its true errors).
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
#include "host_sim/lib/generate.hpp"
#include "host_sim/lib/sample_stream.hpp"
#include "tests/host_sim/six_position_capture.hpp"

#include "string_io.hpp"

namespace calibration_test {

using firmware_test::StringSink;
using firmware_test::StringSource;
using hal::host::SimClock;
using mpu6050::sim::Model;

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

inline app::AppSettings text_settings(mpu6050::AccelRange accel = mpu6050::AccelRange::G4,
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

inline mpu6050::sim::ModelOptions chip(std::uint8_t who_am_i = 0x68) {
    mpu6050::sim::ModelOptions o;
    o.who_am_i = who_am_i;
    o.stream_accel = mpu6050::AccelRange::G4;
    o.stream_gyro = mpu6050::GyroRange::Dps500;
    return o;
}

/// Still, +z up, a gyro bias of (600, -7, 147) LSB at +-500 dps (9.16, -0.11, 2.24 deg/s).
inline std::vector<mpu6050::sim::ModelSample> still(std::size_t n) {
    std::vector<mpu6050::sim::ModelSample> s;
    for (std::size_t i = 0; i < n; ++i) {
        const auto j = static_cast<std::int16_t>(static_cast<int>(i % 5) - 2);
        s.push_back({j, static_cast<std::int16_t>(-j), static_cast<std::int16_t>(8192 + j), 0,
                     static_cast<std::int16_t>(600 + j), -7, 147});
    }
    return s;
}

/// The same turning slowly about z: no calibration at rest can be taken.
inline std::vector<mpu6050::sim::ModelSample> turning(std::size_t n) {
    auto s = still(n);
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i].gz = static_cast<std::int16_t>(i * 3);
    }
    return s;
}

inline double dps(std::int32_t q24) {
    return q24 / 16777216.0 * 180.0 / 3.14159265358979323846;
}

/// A six-position capture of the realistic sensor (gen --scenario six-position --sensor-seed).
struct SixCapture {
    imu_sim::ModelStream stream;
    double rate_hz = 0;
    double offset_g[3] = {};
    double scale[3] = {};
};

inline SixCapture six_capture(std::uint64_t seed) {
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

/// Six faces at +-4 g (8192 LSB per g), each held 2.5 s after 0.5 s of turning, with the
/// offsets `o` (LSB) and scales `k` of a known sensor; then +z up again.
inline std::vector<mpu6050::sim::ModelSample> six_faces(const int (&o)[3], const double (&k)[3]) {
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

/// Both scalar types of the filters: float (the F411) and Q7.24 (the F103).
using Scalars = ::testing::Types<float, fusion::fixed::Q24>;

} // namespace calibration_test
