#pragma once
// `imu-sim live`: the firmware application (driver, filter bank, protocol) on a Linux board, over
// i2c-dev (hal/linux), paced by the clock, its output decoded as `imu-sim decode` decodes the
// board's, and every bus transaction recorded in the trace format.
//
// Why a recording replays exactly (`imu-sim replay` gives the same rows, bit for bit): the
// application's clock here is the replay's (hal/trace/record_clock.hpp): the start time of the
// transaction done last, as the recorder stamped it. Every time the driver and the application
// see is a trace time, and every wait is in the trace's times; the settings are those the
// replay derives from the recorded `@config:` and `@address:`. The pacing (sleep until the next
// sample deadline) happens outside the application, between steps.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "drivers/mpu6050/health.hpp"
#include "drivers/mpu6050/sensor_calibration.hpp"
#include "firmware/app/app_settings.hpp"
#include "firmware/protocol/output.hpp"
#include "hal/host/trace_record.hpp"
#include "hal/linux/i2c_dev.hpp"
#include "host_sim/lib/decode_session.hpp"

namespace imu_sim {

/// The time of a live run: the monotonic clock on a board (hal/linux/monotonic_clock.hpp), a
/// simulated one in the tests.
class LiveTime {
  public:
    /// Microseconds since the run's origin.
    virtual std::uint64_t now_us() = 0;
    /// Returns once now_us() >= t_us.
    virtual void sleep_until_us(std::uint64_t t_us) = 0;

  protected:
    LiveTime() = default;
    LiveTime(const LiveTime&) = default;
    LiveTime& operator=(const LiveTime&) = default;
    ~LiveTime() = default;
};

struct LiveOptions {
    std::string device = "/dev/i2c-1"; ///< for the trace's metadata and messages
    std::uint8_t address = 0x68;       ///< 0x69 with AD0 high
    std::uint32_t rate_hz = 200;       ///< sample rate (the driver's default)
    std::string filter = "robust";     ///< classic, robust, classic-fixed, robust-fixed
    /// The protocol between the application and the decoder (as `replay --mode`).
    protocol::OutputMode mode = protocol::OutputMode::Binary;
    std::optional<std::uint64_t> max_samples; ///< stop after this many estimates
    std::optional<double> max_seconds;        ///< stop after this long (the run's clock)
    const std::atomic<bool>* stop = nullptr;  ///< set (e.g. by SIGINT) to stop after a sample
    /// Applied to every sample before the filter, as `replay --calibration` does (the recording
    /// stays raw: replayed with the same calibration it gives the same rows).
    std::optional<mpu6050::SensorCalibration> calibration;
    /// Each estimate row as it is decoded (decode's rows); when empty (and on_sample too) they
    /// go to LiveRun::rows.
    std::function<void(const EstimateRow&)> on_row;
    /// Each decoded sample with the decoder's counters (decode's on_sample): what `live` writes.
    std::function<void(const decode::DecodedSample&, const decode::DecodeStats&)> on_sample;
    /// Device messages ("sensor ready, WHO_AM_I 68", ...), already made printable.
    std::function<void(const std::string&)> on_message;
    /// After every sample period (e.g. to flush the output).
    std::function<void()> on_idle;
};

struct LiveRun {
    hal::host::Trace trace;        ///< the bus traffic with its metadata: save_trace() it
    std::string uart;              ///< the application's output bytes
    std::vector<EstimateRow> rows; ///< without on_row
    decode::DecodeStats stats;     ///< the decoder's counters
    app::AppCounters counters{};
    mpu6050::Health health{};
    std::uint32_t period_us = 0;
    int last_errno = 0;      ///< the bus's last errno (0: none)
    std::string stop_reason; ///< "--samples reached", "--duration reached", "interrupted"
    std::string error;       ///< non-empty: bring-up failed or the driver gave up
};

/// The application settings of a live run: those `imu-sim replay` derives from the trace's
/// `@config:` and `@address:`, so the two run alike. `error` set when the options are invalid.
app::AppSettings live_settings(const LiveOptions& options, std::string& error);

/// Runs the application over `io` until a limit or a stop request: bring-up, then one sample
/// per period, each deadline waited for on `time`. Every wait is bounded by a period or by the
/// driver's own bounds.
LiveRun run_live(hal::linux_os::I2cDevIo& io, LiveTime& time, const LiveOptions& options);

/// The end-of-run report, one counter per line.
std::string format_live_summary(const LiveRun& run);

} // namespace imu_sim
