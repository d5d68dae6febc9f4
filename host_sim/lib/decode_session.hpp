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

/// Auto: both decoders read the stream from its first byte until one of them finds a valid
/// sample (a CRC-checked frame, or a line with every field valid and a unit quaternion); from
/// then on only that one. Device messages found before are kept and passed on once the mode is
/// known (the winner's only), or at the end when only one decoder found any.
enum class StreamMode { Binary, Text, Auto };

/// "binary", "text" or "auto".
const char* to_string(StreamMode mode);
/// The mode of one of those names (anything else: Auto; the commands' --mode choices are
/// checked before).
StreamMode stream_mode(const std::string& name);

/// A command for the device and what came back.
struct CommandReply {
    std::string command;              ///< the line sent (without its "\r\n")
    std::vector<std::string> replies; ///< the device's messages read while waiting
    bool answered = false;            ///< a reply ("ok...", "error...", "status...") came
    bool refused = false;             ///< that reply was "error..."
};

struct DecodeOptions {
    std::string input; ///< file path, "-" for stdin, or a terminal device
    StreamMode mode = StreamMode::Binary;
    unsigned baud = 115200;                  ///< serial ports only
    std::optional<std::uint64_t> max_frames; ///< stop after this many valid samples
    std::optional<double> max_seconds;       ///< stop after this much wall-clock time
    const std::atomic<bool>* stop = nullptr; ///< set (e.g. by SIGINT) to stop reading
    /// Serial ports only: command lines sent one by one before decoding, each followed by a
    /// wait of at most command_timeout_s for the device's reply (a message starting with "ok",
    /// "error" or "status"); samples read meanwhile are not decoded into rows.
    std::vector<std::string> commands;
    double command_timeout_s = 2.0;
    bool commands_only = false; ///< stop after the commands' replies (`imu-sim send`)
    /// Device messages as they arrive (may be empty), already made printable.
    std::function<void(const std::string&)> on_message;
    /// Each estimate row as soon as it is decoded. When set, DecodeRun::rows stays empty.
    std::function<void(const EstimateRow&)> on_row;
    /// Each decoded sample (sequence, unwrapped time, quaternion, flags) as soon as it is
    /// decoded, with the counters so far; called before on_row. When set without on_row,
    /// DecodeRun::rows stays empty too.
    std::function<void(const DecodedSample&, const DecodeStats&)> on_sample;
    /// Called after every read or poll timeout, at most 50 ms apart (e.g. to flush the output).
    std::function<void()> on_idle;
};

struct DecodeRun {
    std::vector<EstimateRow> rows; ///< t_s (unwrapped time / 1e6), q; empty with on_row
    DecodeStats stats;
    bool serial = false;
    StreamMode mode = StreamMode::Binary; ///< the mode decoded (Auto: none was recognised)
    std::vector<CommandReply> commands;   ///< one per command sent, in order
    std::string stop_reason;              ///< "end of file", "--count reached", "interrupted", ...
    std::string error;                    ///< non-empty: the input could not be read at all
};

DecodeRun run_decode(const DecodeOptions& options);

/// The decoder of a stream fed piece by piece: run_decode's, and `imu-sim live`'s over the
/// application's output as it is made. One mode, or both until one recognises the stream
/// (StreamMode::Auto, above). Samples go to options.on_sample and rows to options.on_row when
/// set, else rows into run.rows; messages to options.on_message. `run` must outlive the
/// decoder (the options are copied).
class StreamDecoder {
  public:
    /// `keep_both` (Auto only): both decoders read everything and every message is passed on at
    /// once, whichever decoder found it (waiting for a command's reply, which comes in the mode
    /// the command may have just set).
    StreamDecoder(StreamMode mode, DecodeRun& run, const DecodeOptions& options,
                  bool keep_both = false);
    StreamDecoder(const StreamDecoder&) = delete;
    StreamDecoder& operator=(const StreamDecoder&) = delete;

    void feed(const std::uint8_t* data, std::size_t n);
    /// End of input: an unterminated last frame or line is decoded if whole; then resolve().
    void finish();
    /// Still undecided: when only one decoder found device messages, the stream is that
    /// decoder's (a device that sends no samples, e.g. only replies) and its messages are
    /// passed on.
    void resolve();
    /// The mode decided (Auto while undecided).
    [[nodiscard]] StreamMode mode() const { return decided_; }
    [[nodiscard]] const DecodeStats& stats() const;

  private:
    DecodeSinks sinks(StreamMode own);
    void decide(StreamMode m);
    void deliver(const DecodedSample& s);

    DecodeRun& run_;
    DecodeOptions options_; ///< a copy: the sinks, whatever the caller's options' lifetime
    bool keep_both_;
    StreamMode decided_ = StreamMode::Auto;
    std::optional<BinaryFrameDecoder> binary_;
    std::optional<TextLineDecoder> text_;
    std::vector<std::string> held_[2]; ///< messages before the mode is known: binary, text
};

/// Feeds a whole buffer through a decoder of `mode` (tests, and the same path run_decode uses).
DecodeRun decode_bytes(const std::string& bytes, StreamMode mode);

/// The end-of-run report, one counter per line.
std::string format_summary(const DecodeRun& run);

} // namespace imu_sim::decode
