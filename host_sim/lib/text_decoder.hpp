#pragma once
// Streaming decoder for text mode (firmware/protocol/text_line.hpp, docs/protocol.md): splits on
// LF (CR before it is dropped), parses `seq,t_us,qw,qx,qy,qz[,e1,e2,e3],flags`, and reports '#'
// lines as device messages. A line is malformed unless it has 7 or 10 fields, decimal integers
// for sequence, time and flags (0..255), and four quaternion components with the same number
// of decimals (catches a dropped digit, the usual UART overrun damage). Text has no CRC: a
// well-formed line is still refused (counted as invalid) when its quaternion is not unit to
// within its decimals, and its time goes through the SampleTimeline.
// The partial line before the first LF (joining mid-stream) and an unterminated tail are used
// if whole, else counted as garbage only; so is a line ended by 0x00 (a byte text never has,
// ending every binary frame: a stream that switches from binary to text resyncs at once).
#include <cstddef>
#include <cstdint>
#include <string>

#include "host_sim/lib/decode_types.hpp"

namespace imu_sim::decode {

/// Longest text line accepted (the firmware's lines are at most 106 bytes).
inline constexpr std::size_t kMaxTextLineBytes = 256;

class TextLineDecoder {
  public:
    explicit TextLineDecoder(DecodeSinks sinks);

    void feed(const std::uint8_t* data, std::size_t n);
    /// End of input: handles an unterminated last line.
    void finish();
    [[nodiscard]] const DecodeStats& stats() const { return stats_; }

  private:
    void line_done(bool lenient);
    /// Why the line is not a sample, or nullptr when `out` holds one.
    const char* parse(DecodedSample& out, std::uint32_t& time_us, std::size_t& decimals) const;

    DecodeSinks sinks_;
    DecodeStats stats_;
    SampleTimeline timeline_;
    std::string line_;
    std::size_t line_bytes_ = 0;
    std::uint64_t offset_ = 0;
    std::uint64_t line_start_ = 0;
    bool synced_ = false;
    bool cr_last_ = false; ///< the last byte of the current line was CR
};

} // namespace imu_sim::decode
