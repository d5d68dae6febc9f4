#pragma once
// Shared pieces of the host-side protocol decoders (frame_decoder.hpp for binary mode,
// text_decoder.hpp for text mode): the decoded sample, the counters reported by
// `imu-sim decode`, and the sequence/timestamp tracking both modes use.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace imu_sim::decode {

/// The sensor values sent with a sample (`raw on`: binary frame type 3, or the text columns).
struct SampleValues {
    std::array<double, 3> gyro_rad_s;
    std::array<double, 3> accel_g;
    double temp_c;
};

struct DecodedSample {
    std::uint32_t sequence = 0;
    std::uint64_t time_us = 0;    ///< the wire's 32-bit time, unwrapped across 2^32 wraps
    std::array<double, 4> q = {}; ///< w, x, y, z as sent (Q30 / 2^30 or the text's decimals)
    std::uint8_t flags = 0;
    std::optional<SampleValues> values; ///< with the sensor-values output only
};

struct DecodeStats {
    std::uint64_t frames = 0;        ///< valid samples decoded
    std::uint64_t crc_errors = 0;    ///< binary frames whose CRC did not match
    std::uint64_t malformed = 0;     ///< bad COBS, bad length/version/type, bad text line
    std::uint64_t garbage_bytes = 0; ///< bytes skipped: not part of any valid frame or line
    std::uint64_t gaps = 0;          ///< times the sequence jumped forward
    std::uint64_t frames_lost = 0;   ///< samples missing in those jumps (wrap-around aware)
    std::uint64_t restarts = 0;      ///< sequence went back or repeated (device reset)
    std::uint64_t time_jumps = 0;    ///< device time discontinuities (a pause, a clock reset)
    std::uint64_t invalid = 0;       ///< well-formed samples refused: a quaternion that is not
                                     ///< unit or flagged out of range, a time that follows
                                     ///< neither neighbour (a CRC collision, a damaged line)
    std::uint64_t messages = 0;      ///< device messages (binary type 2, text '#' lines)
    std::string first_problem;       ///< "byte N: what" for the first error, empty if none

    void note_problem(std::uint64_t offset, const std::string& what);
};

/// Binary frames carry Q30: the norm of a unit quaternion is 1 to within rounding (about 1e-9)
/// and the filters' float normalisation (about 1e-7).
inline constexpr double kBinaryNormTolerance = 1e-4;

/// Why a sample's quaternion breaks the protocol's promise (docs/protocol.md: a unit
/// quaternion, each component within +-1), or nullptr: a component out of range
/// (`components_in_range` false), |q| further than `tolerance` from 1, or the device's own
/// kQuatOutOfRange flag.
const char* check_unit_quaternion(const DecodedSample& sample, bool components_in_range,
                                  double tolerance);

/// Receives decoded samples and device messages as they are found.
struct DecodeSinks {
    std::function<void(const DecodedSample&)> sample;
    std::function<void(const std::string&)> message;
};

/// Puts decoded samples on one time line: counts sequence gaps and restarts, unwraps the 32-bit
/// microsecond time, and never lets one bad time shift the samples after it.
///  - The time advances by (t - t_last) mod 2^32 when that is plausible for the sequence
///    advance k: less than 2^31 us, and at most 8 k periods + 2 s once the period is known (a
///    running mean of the steps). So the real 71.6-minute wrap unwraps, and a time that goes
///    back does not.
///  - A sample whose time is not plausible is held back. If the next sample follows the last
///    accepted one, the held sample was the odd one (a CRC collision, a damaged text line): it
///    is dropped and counted as invalid. If the next sample follows the held one, the device
///    time really jumped (a long pause, a clock reset): the jump is counted in time_jumps, and
///    the time line continues from the held sample (forward by the jump, or restarted from its
///    time when it went back).
///  - A sequence that goes back or repeats is a device restart: the time line restarts too.
/// Samples are released through `emit`, in order, with time_us unwrapped; a sample held at the
/// end of the input is dropped by finish().
class SampleTimeline {
  public:
    using Emit = std::function<void(const DecodedSample&)>;

    /// A valid sample with its wire time; `offset` is its byte offset in the stream.
    void add(DecodedSample sample, std::uint32_t wire_time_us, std::uint64_t offset,
             DecodeStats& stats, const Emit& emit);
    /// End of input: drops a sample still held.
    void finish(DecodeStats& stats);

  private:
    struct Held {
        DecodedSample sample;
        std::uint32_t wire_time_us;
        std::uint64_t offset;
    };
    [[nodiscard]] bool plausible(std::uint32_t advance, std::uint32_t forward_us) const;
    void drop_held(DecodeStats& stats);
    /// Accepts `sample` `advance` sequence steps and `forward_us` after the last one.
    void accept(DecodedSample sample, std::uint32_t wire_time_us, std::uint32_t advance,
                std::uint64_t unwrapped_us, DecodeStats& stats, const Emit& emit);

    bool have_last_ = false;
    std::uint32_t last_sequence_ = 0;
    std::uint32_t last_wire_us_ = 0;
    std::uint64_t last_unwrapped_us_ = 0;
    std::uint64_t period_us_ = 0; ///< mean time per sequence step; 0 = not known yet
    std::optional<Held> held_;
};

} // namespace imu_sim::decode
