#pragma once
// Shared pieces of the host-side protocol decoders (frame_decoder.hpp for binary mode,
// text_decoder.hpp for text mode): the decoded sample, the counters reported by
// `imu-sim decode`, and the sequence/timestamp tracking both modes use.
#include <array>
#include <cstdint>
#include <functional>
#include <string>

namespace imu_sim::decode {

struct DecodedSample {
    std::uint32_t sequence;
    std::uint64_t time_us;   ///< the wire's 32-bit time, unwrapped across 2^32 wraps
    std::array<double, 4> q; ///< w, x, y, z as sent (Q30 / 2^30 or the text's decimals)
    std::uint8_t flags;
};

struct DecodeStats {
    std::uint64_t frames = 0;        ///< valid samples decoded
    std::uint64_t crc_errors = 0;    ///< binary frames whose CRC did not match
    std::uint64_t malformed = 0;     ///< bad COBS, bad length/version/type, bad text line
    std::uint64_t garbage_bytes = 0; ///< bytes skipped: not part of any valid frame or line
    std::uint64_t gaps = 0;          ///< times the sequence jumped forward
    std::uint64_t frames_lost = 0;   ///< samples missing in those jumps (wrap-around aware)
    std::uint64_t restarts = 0;      ///< sequence went back or repeated (device reset)
    std::uint64_t messages = 0;      ///< device messages (binary type 2, text '#' lines)
    std::string first_problem;       ///< "byte N: what" for the first error, empty if none

    void note_problem(std::uint64_t offset, const std::string& what);
};

/// Receives decoded samples and device messages as they are found.
struct DecodeSinks {
    std::function<void(const DecodedSample&)> sample;
    std::function<void(const std::string&)> message;
};

/// Counts sequence gaps and restarts and unwraps the 32-bit microsecond timestamp.
/// A sequence k ahead of the expected one (mod 2^32, k < 2^31) is a gap of k lost frames; a
/// backward jump or a repeat is a restart (the device was reset), after which time unwrapping
/// starts again. The time wraps when it is smaller than the last one: a wrap of 2^32 us.
class SequenceTracker {
  public:
    /// Accounts for one valid sample; returns its unwrapped time in microseconds.
    std::uint64_t accept(std::uint32_t sequence, std::uint32_t time_us, DecodeStats& stats);

    /// For lines without a CRC (text mode): a sample whose sequence moves forward but whose time
    /// is more than 2^31 us behind the last one (mod 2^32, RFC 1982 serial-number order) is not a
    /// wrap but a damaged time field (a dropped digit on an overrun UART). Returns the problem,
    /// or nullptr when `time_us` is in order. A damaged sample is not to be accepted; the time
    /// resynchronises on it, so one bad digit costs one line, not every later timestamp.
    const char* reject_backward_time(std::uint32_t sequence, std::uint32_t time_us);

  private:
    bool have_last_ = false;
    std::uint32_t last_sequence_ = 0;
    std::uint32_t last_time_us_ = 0;
    std::uint64_t epoch_us_ = 0;
};

} // namespace imu_sim::decode
