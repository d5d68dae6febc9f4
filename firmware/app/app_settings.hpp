#pragma once
// What an Application is set up with (firmware/app/application.hpp): one AppSettings holding the
// sensor configuration, the filter settings and the output settings, the counters it keeps, and
// the sample-time arithmetic of the loop.
#include <cstdint>

#include "drivers/mpu6050/config.hpp"
#include "firmware/protocol/output_mode.hpp"
#include "firmware/protocol/text_line.hpp"
#include "fusion/filter/settings.hpp"

namespace app {

/// The settings of the two filters an image carries (fusion/filter/settings.hpp).
struct FilterSettings {
    fusion::filter::ClassicSettings classic{};
    fusion::filter::RobustSettings robust{};
};

struct AppSettings {
    mpu6050::Config sensor{}; ///< the driver's configuration
    FilterSettings filters{}; ///< both filters' settings (the `beta` command changes the gain)
    protocol::OutputMode mode = protocol::OutputMode::Binary;
    std::uint32_t divider = 1;   ///< send every N-th sample
    std::uint32_t baud = 115200; ///< the divider is raised until the output fits
    protocol::TextOptions text{};
    bool sensor_values = false;         ///< the sensor values with each sample (`raw on`)
    std::uint8_t bring_up_attempts = 4; ///< driver.init() calls, back-off 100 ms doubling to 5 s
    bool announce = true;               ///< status lines (sensor found, errors) on the UART
};

struct AppCounters {
    std::uint32_t samples = 0;     ///< samples read and given to the filter
    std::uint32_t read_errors = 0; ///< reads that yielded no sample (the driver says why)
    std::uint32_t missed = 0;      ///< samples lost between reads, from the sample times
    std::uint32_t outputs = 0;     ///< output frames or lines written
    std::uint32_t commands = 0;    ///< command lines executed
    std::uint32_t command_errors = 0;
};

/// The expected sample period from the configuration, integer microseconds (RM §4.2:
/// rate = gyro output rate / (1 + SMPLRT_DIV)).
constexpr std::uint32_t sample_period_us(const mpu6050::Config& c) {
    const std::uint8_t dlpf = mpu6050::effective_dlpf(c);
    return (1U + mpu6050::smplrt_div_for(c.sample_rate_hz, dlpf)) *
           (1'000'000U / mpu6050::gyro_output_rate_hz(dlpf));
}

/// Samples lost between two reads `dt_us` apart: none up to 1.5 periods, then the rounded
/// number of periods minus the one that arrived, saturated at UINT32_MAX. In 64 bits, so a gap
/// longer than 2^32 us (71.6 minutes) is counted in full; rounded from the quotient and
/// remainder, so no sum can wrap.
constexpr std::uint32_t missed_between(std::uint64_t dt_us, std::uint32_t period_us) {
    if (period_us == 0U || dt_us <= period_us + period_us / 2U) {
        return 0;
    }
    const std::uint64_t whole = dt_us / period_us;
    const std::uint64_t rest = dt_us % period_us;
    const std::uint64_t missed = whole - 1U + (rest >= period_us - period_us / 2U ? 1U : 0U);
    return missed > 0xFFFFFFFFULL ? 0xFFFFFFFFU : static_cast<std::uint32_t>(missed);
}

/// a + b, saturated at UINT32_MAX (a counter that stops rather than wraps).
constexpr std::uint32_t saturating_add(std::uint32_t a, std::uint32_t b) {
    return b > 0xFFFFFFFFU - a ? 0xFFFFFFFFU : a + b;
}

/// Settings an application can run with: a valid sensor configuration and filter settings.
constexpr bool is_valid(const AppSettings& s) {
    return mpu6050::is_valid(s.sensor) &&
           fusion::filter::validate(s.filters.classic) == fusion::filter::SettingsError::Ok &&
           fusion::filter::validate(s.filters.robust) == fusion::filter::SettingsError::Ok;
}

} // namespace app
