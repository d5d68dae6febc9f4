#pragma once
// The reusable part of `imu-sim decode`: read a byte stream from a file, a FIFO or pipe, stdin
// ("-") or a serial port, decode it in binary or text mode, and hand each estimate row on as it
// is decoded (or collect them), with the counters. Every wait is bounded by a 50 ms poll, so a
// stop request (Ctrl-C), --seconds and --count are honoured within one poll, on any input.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/lib/decode_types.hpp"
#include "host_sim/lib/estimate_csv.hpp"
#include "host_sim/lib/frame_decoder.hpp"
#include "host_sim/lib/text_decoder.hpp"

namespace imu_sim::decode {

enum class StreamMode { Binary, Text };

struct DecodeOptions {
    std::string input; ///< file path, "-" for stdin, or a terminal device
    StreamMode mode = StreamMode::Binary;
    unsigned baud = 115200;                  ///< serial ports only
    std::optional<std::uint64_t> max_frames; ///< stop after this many valid samples
    std::optional<double> max_seconds;       ///< stop after this much wall-clock time
    const std::atomic<bool>* stop = nullptr; ///< set (e.g. by SIGINT) to stop reading
    /// Device messages as they arrive (may be empty), already made printable.
    std::function<void(const std::string&)> on_message;
    /// Each estimate row as soon as it is decoded. When set, DecodeRun::rows stays empty.
    std::function<void(const EstimateRow&)> on_row;
    /// Called after every read or poll timeout, at most 50 ms apart (e.g. to flush the output).
    std::function<void()> on_idle;
};

struct DecodeRun {
    std::vector<EstimateRow> rows; ///< t_s (unwrapped time / 1e6), q; empty with on_row
    DecodeStats stats;
    bool serial = false;
    std::string stop_reason; ///< "end of file", "--count reached", "interrupted", ...
    std::string error;       ///< non-empty: the input could not be read at all
};

DecodeRun run_decode(const DecodeOptions& options);

/// The decoder of one mode fed piece by piece: run_decode's, and `imu-sim live`'s over the
/// application's output as it is made. Rows go to options.on_row when set, else into run.rows;
/// messages to options.on_message. `run` must outlive the decoder.
class StreamDecoder {
  public:
    StreamDecoder(StreamMode mode, DecodeRun& run, const DecodeOptions& options);
    void feed(const std::uint8_t* data, std::size_t n);
    /// End of input: an unterminated last frame or line is decoded if whole.
    void finish();
    [[nodiscard]] const DecodeStats& stats() const;

  private:
    std::optional<BinaryFrameDecoder> binary_;
    std::optional<TextLineDecoder> text_;
};

/// Feeds a whole buffer through a decoder of `mode` (tests, and the same path run_decode uses).
DecodeRun decode_bytes(const std::string& bytes, StreamMode mode);

/// The end-of-run report, one counter per line.
std::string format_summary(const DecodeRun& run);

} // namespace imu_sim::decode
