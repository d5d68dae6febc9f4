#pragma once
// The sample loop of the application: the sensor brought up with retries and back-off, then per
// sample one read (one 14-byte burst: the driver's guarantees apply), the measured dt, the
// samples missed since the last read (from the sample times), and the filter update. It knows
// nothing of the UART: the application sends what output() gives it.
#include <cstdint>
#include <type_traits>

#include "drivers/mpu6050/mpu6050.hpp"
#include "drivers/mpu6050/sensor_calibration.hpp"
#include "firmware/app/app_settings.hpp"
#include "firmware/protocol/sample.hpp"

namespace app {

/// `Calibration` corrects the sample's physical units before the filter
/// (drivers/mpu6050/sensor_calibration.hpp); the default, NoCalibration, is the raw conversion.
template <class Bus, class Clock, class Filters, class Calibration = mpu6050::NoCalibration>
class SampleLoop {
  public:
    using Sensor = mpu6050::Mpu6050<Bus, Clock>;
    using CalibrationType = Calibration;

    SampleLoop(Bus& bus, Clock& clock, const AppSettings& settings,
               const typename Filters::Coefficients& coefficients)
        : clock_{clock}, sensor_{bus, clock, settings.sensor}, filters_{coefficients},
          filter_settings_{settings.filters},
          period_us_{sample_period_us(settings.sensor)}, attempts_{settings.bring_up_attempts} {}

    /// Longest wait between two bring-up attempts (the doubling stops there).
    static constexpr std::uint32_t kMaxBackoffMs = 5000;

    /// Up to bring_up_attempts tries of the driver's whole bring-up (which itself retries),
    /// waiting 100, 200, 400 ms ... (at most kMaxBackoffMs) between them. `report(status)` is
    /// called after every try (the application tells the console).
    template <class Report> mpu6050::Status bring_up(Report&& report) {
        mpu6050::Status status = mpu6050::fail(mpu6050::ErrorCode::NotReady);
        std::uint32_t backoff_ms = 100;
        for (std::uint8_t attempt = 0; attempt < attempts_; ++attempt) {
            status = sensor_.init();
            report(status);
            if (status.ok()) {
                have_last_ = false;
                return status;
            }
            if (sensor_.health().fatal) {
                break;
            }
            clock_.delay_us(backoff_ms * 1000U);
            backoff_ms = backoff_ms >= kMaxBackoffMs / 2U ? kMaxBackoffMs : backoff_ms * 2U;
        }
        return status;
    }

    /// One sample: read and update. A failed read gives no sample, and the next output carries
    /// kSensorError; samples lost between reads are counted and flagged (kSamplesMissed).
    mpu6050::Status step() {
        const auto read = sensor_.read();
        if (!read.ok()) {
            ++read_errors_;
            pending_flags_ =
                static_cast<std::uint8_t>(pending_flags_ | protocol::status::kSensorError);
            return mpu6050::Status{hal::Err<mpu6050::Error>{read.error()}};
        }
        const mpu6050::Sample& s = read.value();
        std::uint32_t dt_us = period_us_; // the first sample after bring-up: nominal period
        if (have_last_) {
            const std::uint64_t dt = s.t_us - last_t_us_;
            dt_us = dt > 0xFFFFFFFFULL ? 0xFFFFFFFFU : static_cast<std::uint32_t>(dt);
            const std::uint32_t missed = missed_between(dt, period_us_);
            if (missed != 0U) {
                missed_ = saturating_add(missed_, missed);
                pending_flags_ =
                    static_cast<std::uint8_t>(pending_flags_ | protocol::status::kSamplesMissed);
            }
        }
        have_last_ = true;
        last_t_us_ = s.t_us;
        last_ = s;
        if constexpr (std::is_same_v<Calibration, mpu6050::NoCalibration>) {
            (void)filters_.update(s, dt_us); // any filter bank: the raw conversion
        } else {
            (void)filters_.update(s, dt_us, calibration_);
        }
        ++samples_;
        return {};
    }

    /// The estimate for the wire at the last sample's time, with the flags gathered since the
    /// last output (which it clears).
    protocol::Sample output(std::uint32_t sequence) {
        const protocol::Sample sample =
            filters_.output(sequence, static_cast<std::uint32_t>(last_t_us_), pending_flags_);
        pending_flags_ = 0;
        return sample;
    }

    /// The last sample's sensor values (for the sensor-values output), in integers: the driver's
    /// Q7.24 conversions and the die temperature in centi-degC.
    [[nodiscard]] protocol::SensorValues sensor_values() const {
        protocol::SensorValues v;
        const auto g = last_.gyro_rad_s_q24();
        const auto a = last_.accel_g_q24();
        const fusion::fixed::Q24 gyro[3] = {g.x, g.y, g.z};
        const fusion::fixed::Q24 accel[3] = {a.x, a.y, a.z};
        for (unsigned i = 0; i < 3U; ++i) {
            v.gyro_q24[i] = gyro[i].raw();
            v.accel_q24[i] = accel[i].raw();
        }
        v.temp_cdeg = mpu6050::temperature_cdeg(last_.raw.temp, last_.mpu6500);
        return v;
    }

    /// The next sample starts the time line again (nominal dt, no missed samples): after a
    /// filter reset or change, a calibration, a re-initialisation.
    void restart() { have_last_ = false; }

    /// The filter gain: the selected filter's beta in the settings, validated (float banks).
    bool set_beta(float beta) {
        FilterSettings s = filter_settings_;
        (filters_.selected() == Filters::kClassic ? s.classic.beta : s.robust.beta) = beta;
        if (filters_.configure(s) != fusion::filter::SettingsError::Ok) {
            return false;
        }
        filter_settings_ = s;
        return true;
    }

    /// The calibration applied to every later sample.
    void set_calibration(const Calibration& calibration) { calibration_ = calibration; }

    /// The last sample read (board axes, raw).
    [[nodiscard]] const mpu6050::Sample& last_sample() const { return last_; }
    [[nodiscard]] Sensor& sensor() { return sensor_; }
    [[nodiscard]] const Sensor& sensor() const { return sensor_; }
    [[nodiscard]] Filters& filters() { return filters_; }
    [[nodiscard]] std::uint32_t period_us() const { return period_us_; }
    [[nodiscard]] std::uint32_t samples() const { return samples_; }
    [[nodiscard]] std::uint32_t read_errors() const { return read_errors_; }
    [[nodiscard]] std::uint32_t missed() const { return missed_; }

  private:
    Clock& clock_;
    Sensor sensor_;
    Filters filters_;
    FilterSettings filter_settings_;
    std::uint32_t period_us_;
    std::uint8_t attempts_;
    std::uint32_t samples_ = 0;
    std::uint32_t read_errors_ = 0;
    std::uint32_t missed_ = 0;
    std::uint64_t last_t_us_ = 0;
    mpu6050::Sample last_{}; ///< the last sample read (its sensor values go out on request)
    bool have_last_ = false;
    std::uint8_t pending_flags_ = 0;
    /// Last, so that the empty NoCalibration takes a byte of the tail padding, not more RAM.
    Calibration calibration_{};
};

} // namespace app
