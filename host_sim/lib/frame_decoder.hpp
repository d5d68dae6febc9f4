#pragma once
// Streaming decoder for binary mode (firmware/protocol/binary_frame.hpp, docs/protocol.md): takes
// byte chunks of any size, splits on 0x00, COBS-decodes, checks length, CRC, version and type,
// and hands valid samples and messages to the sinks. Resynchronises at every 0x00: a corrupted
// frame costs that frame only. Bytes glued in front of a frame without a 0x00 between (noise on
// an idle line, boot messages, text before a switch to binary mode) are skipped: a failed
// segment whose longest tail that is a whole COBS chain forms a valid frame (sample or message)
// yields that frame, and only the prefix is garbage. The segment before the first
// 0x00 (joining mid-stream) and an unterminated tail are decoded if whole, else counted as
// garbage only (no error). A CRC-valid sample is still refused (counted as invalid) when its
// quaternion breaks the protocol's promise: a component beyond +-2^30 in Q30, a norm not 1, or
// the device's own out-of-range flag; its time goes through the SampleTimeline.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "host_sim/lib/decode_types.hpp"

namespace imu_sim::decode {

class BinaryFrameDecoder {
  public:
    explicit BinaryFrameDecoder(DecodeSinks sinks);

    void feed(const std::uint8_t* data, std::size_t n);
    /// End of input: decodes or discards an unterminated last segment.
    void finish();
    [[nodiscard]] const DecodeStats& stats() const { return stats_; }

  private:
    /// Handles one segment (bytes between delimiters). `lenient`: failures count as garbage only.
    void segment_done(bool lenient);
    /// Adds non-delimiter bytes to the segment, keeping at most kMaxSegment of them.
    void append(const std::uint8_t* data, std::size_t n);
    /// Decodes one COBS-encoded frame; on failure returns the reason and sets `crc_error`.
    const char* try_frame(const std::uint8_t* encoded, std::size_t n, bool& crc_error);

    DecodeSinks sinks_;
    DecodeStats stats_;
    SampleTimeline timeline_;
    std::vector<std::uint8_t> segment_;
    std::vector<std::uint8_t> decoded_;
    std::size_t segment_bytes_ = 0; ///< bytes in this segment (segment_ keeps at most a bound)
    std::uint64_t offset_ = 0;      ///< bytes fed so far
    std::uint64_t segment_start_ = 0;
    bool synced_ = false; ///< a 0x00 has been seen
};

} // namespace imu_sim::decode
