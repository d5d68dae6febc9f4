#pragma once
// The reusable part of `imu-sim decode`: read a byte stream from a file, stdin ("-") or a serial
// port, decode it in binary or text mode, and collect the estimate rows and the counters.
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/lib/decode_types.hpp"
#include "host_sim/lib/filter_replay.hpp"

namespace imu_sim::decode {

enum class StreamMode { binary, text };

struct DecodeOptions {
    std::string input; ///< file path, "-" for stdin, or a terminal device
    StreamMode mode = StreamMode::binary;
    unsigned baud = 115200;                  ///< serial ports only
    std::optional<std::uint64_t> max_frames; ///< stop after this many valid samples
    std::optional<double> max_seconds;       ///< stop after this much wall-clock time
    const std::atomic<bool>* stop = nullptr; ///< set (e.g. by SIGINT) to stop reading
    /// Device messages as they arrive (may be empty).
    std::function<void(const std::string&)> on_message;
};

struct DecodeRun {
    std::vector<EstimateRow> rows; ///< t_s (unwrapped time / 1e6), q
    DecodeStats stats;
    bool serial = false;
    std::string stop_reason; ///< "end of file", "--count reached", "interrupted", ...
    std::string error;       ///< non-empty: the input could not be read at all
};

DecodeRun run_decode(const DecodeOptions& options);

/// Feeds a whole buffer through a decoder of `mode` (tests, and the same path run_decode uses).
DecodeRun decode_bytes(const std::string& bytes, StreamMode mode);

/// The end-of-run report, one counter per line.
std::string format_summary(const DecodeRun& run);

} // namespace imu_sim::decode
