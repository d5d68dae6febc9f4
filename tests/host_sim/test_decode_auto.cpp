// The stream's mode told from the stream (StreamMode::Auto, decode_session.hpp) and the
// decoders' resynchronisation across a switch between text and binary mode.
#include <string>

#include <gtest/gtest.h>

#include "firmware/protocol/binary_frame.hpp"
#include "host_sim/lib/decode_session.hpp"
#include "host_sim/lib/frame_decoder.hpp"
#include "host_sim/lib/text_decoder.hpp"
#include "test_decode_support.hpp"

namespace {

using imu_sim::decode::StreamMode;

std::string message_frame(const std::string& text) {
    std::uint8_t out[protocol::kMaxMessageFrameSize] = {};
    const std::size_t n = protocol::encode_message_frame(text.data(), text.size(), out);
    return {reinterpret_cast<const char*>(out), n};
}

void expect_same(const imu_sim::decode::DecodeRun& a, const imu_sim::decode::DecodeRun& b) {
    ASSERT_EQ(a.rows.size(), b.rows.size());
    for (std::size_t i = 0; i < a.rows.size(); ++i) {
        EXPECT_EQ(a.rows[i].t_s, b.rows[i].t_s);
        EXPECT_EQ(a.rows[i].qz, b.rows[i].qz);
    }
    EXPECT_EQ(a.stats.frames, b.stats.frames);
    EXPECT_EQ(a.stats.crc_errors, b.stats.crc_errors);
    EXPECT_EQ(a.stats.malformed, b.stats.malformed);
    EXPECT_EQ(a.stats.garbage_bytes, b.stats.garbage_bytes);
    EXPECT_EQ(a.stats.gaps, b.stats.gaps);
    EXPECT_EQ(a.stats.messages, b.stats.messages);
}

TEST(AutoMode, DecodesEachGoldenStreamAsItsOwnModeWould) {
    for (const auto& [file, mode] : {std::pair{"stream_binary.bin", StreamMode::Binary},
                                     std::pair{"stream_text.txt", StreamMode::Text}}) {
        const std::string bytes = decode_test::golden(file);
        const auto automatic = imu_sim::decode::decode_bytes(bytes, StreamMode::Auto);
        EXPECT_EQ(automatic.mode, mode) << file;
        expect_same(automatic, imu_sim::decode::decode_bytes(bytes, mode));
        EXPECT_EQ(automatic.rows.size(), 8U) << file;
    }
}

TEST(AutoMode, ABinaryStreamIsNotTakenForTextNorTheOtherWayRound) {
    // Text lines never contain a valid COBS frame, binary frames never a valid text line: the
    // wrong decoder of each golden stream finds no sample at all.
    EXPECT_EQ(
        imu_sim::decode::decode_bytes(decode_test::golden("stream_binary.bin"), StreamMode::Text)
            .stats.frames,
        0U);
    EXPECT_EQ(
        imu_sim::decode::decode_bytes(decode_test::golden("stream_text.txt"), StreamMode::Binary)
            .stats.frames,
        0U);
}

TEST(AutoMode, MessagesBeforeTheFirstSampleAreKeptForTheModeThatWins) {
    const std::string text = "# booting\r\n# sensor ready\r\n" +
                             decode_test::text_line(decode_test::sample(1, 0)) +
                             decode_test::text_line(decode_test::sample(1, 1));
    const auto run = imu_sim::decode::decode_bytes(text, StreamMode::Auto);
    EXPECT_EQ(run.mode, StreamMode::Text);
    EXPECT_EQ(run.rows.size(), 2U);
    EXPECT_EQ(run.stats.messages, 2U);
}

TEST(AutoMode, AStreamOfMessagesOnlyIsTheModeWhoseDecoderFoundThem) {
    const auto binary =
        imu_sim::decode::decode_bytes(message_frame("ok: mode binary"), StreamMode::Auto);
    EXPECT_EQ(binary.mode, StreamMode::Binary);
    const auto text = imu_sim::decode::decode_bytes("# ok: mode text\r\n", StreamMode::Auto);
    EXPECT_EQ(text.mode, StreamMode::Text);
    const auto nothing = imu_sim::decode::decode_bytes("hello", StreamMode::Auto);
    EXPECT_EQ(nothing.mode, StreamMode::Auto);
    EXPECT_EQ(nothing.stats.frames, 0U);
}

TEST(ModeSwitch, TheBinaryDecoderFindsAMessageFrameGluedToText) {
    // A board switched to binary: its reply frame follows the text lines without a 0x00 first.
    const std::string text = decode_test::text_line(decode_test::sample(1, 0)) + "# hi\r\n";
    const auto c = decode_test::collect<imu_sim::decode::BinaryFrameDecoder>(
        text + message_frame("ok: mode binary") +
        decode_test::binary_frame(decode_test::sample(1, 1)));
    ASSERT_EQ(c.messages.size(), 1U);
    EXPECT_EQ(c.messages[0], "ok: mode binary");
    EXPECT_EQ(c.samples.size(), 1U);
    EXPECT_EQ(c.stats.garbage_bytes, text.size());
}

TEST(ModeSwitch, TheTextDecoderResyncsAtTheLastFrameDelimiter) {
    // A board switched to text: its reply line follows a binary frame's 0x00 at once.
    const auto c = decode_test::collect<imu_sim::decode::TextLineDecoder>(
        decode_test::binary_frame(decode_test::sample(1, 0)) + "# ok: mode text\r\n" +
        decode_test::text_line(decode_test::sample(1, 1)));
    ASSERT_EQ(c.messages.size(), 1U);
    EXPECT_EQ(c.messages[0], "ok: mode text");
    EXPECT_EQ(c.samples.size(), 1U);
    EXPECT_EQ(c.stats.malformed, 0U); // the frame bytes were garbage, not a damaged line
}

} // namespace
