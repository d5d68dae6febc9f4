#include "host_sim/lib/frame_decoder.hpp"

#include "host_sim/lib/file_io.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "firmware/protocol/binary_frame.hpp"
#include "firmware/protocol/q30.hpp"
#include "firmware/protocol/sample.hpp"

namespace imu_sim::decode {

namespace {
// No valid frame encodes to more bytes than this; of a longer segment only its tail is kept.
constexpr std::size_t kMaxSegment = protocol::cobs_max_encoded_size(protocol::kMaxDecodedFrame);
constexpr std::size_t kMinEncoded = 4U; // a COBS code byte, the header and the CRC

/// True when the COBS code bytes from `s` lead exactly to its end: a frame could start here.
bool cobs_chain_ends_at(const std::uint8_t* s, std::size_t n) {
    std::size_t i = 0;
    while (i < n) {
        if (s[i] == 0U) {
            return false;
        }
        i += s[i];
    }
    return i == n;
}
} // namespace

BinaryFrameDecoder::BinaryFrameDecoder(DecodeSinks sinks) : sinks_{std::move(sinks)} {
    segment_.reserve(2U * kMaxSegment);
    decoded_.resize(protocol::kMaxDecodedFrame);
}

void BinaryFrameDecoder::feed(const std::uint8_t* data, std::size_t n) {
    // Whole runs between delimiters at a time (memchr), as if byte by byte.
    std::size_t i = 0;
    while (i < n) {
        const void* zero = std::memchr(data + i, 0x00, n - i);
        const std::size_t stop =
            zero == nullptr
                ? n
                : static_cast<std::size_t>(static_cast<const std::uint8_t*>(zero) - data);
        append(data + i, stop - i);
        offset_ += stop - i;
        if (zero == nullptr) {
            return;
        }
        segment_done(!synced_);
        synced_ = true;
        segment_start_ = offset_ + 1U;
        ++offset_;
        i = stop + 1U;
    }
}

void BinaryFrameDecoder::append(const std::uint8_t* data, std::size_t n) {
    while (n > 0U) {
        if (segment_.size() == 2U * kMaxSegment) {
            // Too long for any frame: keep only the tail any frame could still end in.
            segment_.erase(segment_.begin(),
                           segment_.end() - static_cast<std::ptrdiff_t>(kMaxSegment));
        }
        const std::size_t take = std::min(n, 2U * kMaxSegment - segment_.size());
        segment_.insert(segment_.end(), data, data + take);
        segment_bytes_ += take;
        data += take;
        n -= take;
    }
}

void BinaryFrameDecoder::finish() {
    segment_done(true);
    timeline_.finish(stats_);
}

void BinaryFrameDecoder::segment_done(bool lenient) {
    const std::size_t n = segment_bytes_;
    segment_bytes_ = 0;
    if (n == 0U) {
        return; // back-to-back delimiters: idle fill, not garbage
    }
    bool crc_error = false;
    const char* problem = "segment longer than any frame";
    if (n <= kMaxSegment) {
        problem = try_frame(segment_.data(), n, crc_error);
    }
    if (problem != nullptr) {
        // Junk glued in front of a good frame (noise, boot text, a switch from text mode): the
        // longest tail that is a whole COBS chain and a valid frame is that frame.
        const std::size_t size = segment_.size();
        const std::size_t first = size > kMaxSegment ? size - kMaxSegment : 1U;
        for (std::size_t p = first; p + kMinEncoded <= size; ++p) {
            bool tail_crc_error = false;
            if (cobs_chain_ends_at(segment_.data() + p, size - p) &&
                try_frame(segment_.data() + p, size - p, tail_crc_error) == nullptr) {
                stats_.garbage_bytes += n - (size - p);
                segment_.clear();
                return;
            }
        }
    }
    segment_.clear();
    if (problem == nullptr) {
        return;
    }
    stats_.garbage_bytes += n;
    if (!lenient) {
        ++(crc_error ? stats_.crc_errors : stats_.malformed);
        stats_.note_problem(segment_start_, problem);
    }
}

const char* BinaryFrameDecoder::try_frame(const std::uint8_t* encoded, std::size_t size,
                                          bool& crc_error) {
    const auto r = protocol::cobs_decode(encoded, size, decoded_.data(), decoded_.size());
    if (!r.ok()) {
        return "invalid COBS encoding";
    }
    const std::size_t n = r.value();
    if (n < 1U + protocol::kCrcSize) {
        return "frame too short";
    }
    if (protocol::crc16_ccitt_false(decoded_.data(), n) != 0U) { // zero residue: CRC sent MSB first
        crc_error = true;
        return "CRC mismatch";
    }
    const std::uint8_t header = decoded_[0];
    if ((header >> 4U) != protocol::kProtocolVersion) {
        return "unsupported protocol version";
    }
    const std::uint8_t type = header & 0x0FU;
    if (type == protocol::kFrameTypeMessage) {
        ++stats_.messages;
        if (sinks_.message) {
            sinks_.message(io::printable(std::string(
                decoded_.begin() + 1, decoded_.begin() + static_cast<std::ptrdiff_t>(n - 2U))));
        }
        return nullptr;
    }
    if (type != protocol::kFrameTypeSample && type != protocol::kFrameTypeSampleValues) {
        return "unknown frame type";
    }
    const bool with_values = type == protocol::kFrameTypeSampleValues;
    if (n != (with_values ? protocol::kSampleValuesPayloadSize : protocol::kSamplePayloadSize)) {
        return "sample frame of wrong length";
    }
    const std::uint8_t* p = decoded_.data();
    DecodedSample s{};
    s.sequence = protocol::load_le32(p + 1);
    const std::uint32_t time_us = protocol::load_le32(p + 5);
    bool in_range = true;
    for (std::size_t i = 0; i < 4U; ++i) {
        const std::int32_t q30 = protocol::load_le32_signed(p + 9 + 4U * i);
        in_range = in_range && q30 >= -protocol::kQ30One && q30 <= protocol::kQ30One;
        s.q[i] = static_cast<double>(q30) / 1073741824.0;
    }
    s.flags = p[25];
    if (with_values) {
        constexpr double kQ24 = 16777216.0; // 2^24
        SampleValues v{};
        for (std::size_t i = 0; i < 3U; ++i) {
            v.gyro_rad_s[i] =
                static_cast<double>(protocol::load_le32_signed(p + 26 + 4U * i)) / kQ24;
            v.accel_g[i] = static_cast<double>(protocol::load_le32_signed(p + 38 + 4U * i)) / kQ24;
        }
        v.temp_c = static_cast<double>(protocol::load_le16_signed(p + 50)) / 100.0;
        s.values = v;
    }
    if (const char* why = check_unit_quaternion(s, in_range, kBinaryNormTolerance)) {
        ++stats_.invalid;
        stats_.note_problem(segment_start_, why);
        return nullptr;
    }
    timeline_.add(s, time_us, segment_start_, stats_, sinks_.sample);
    return nullptr;
}

} // namespace imu_sim::decode
