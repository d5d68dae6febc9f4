// Trace text format v1: round trip, and malformed input reported as `name:line: expected ...`
// (truncated lines, bad hex, unknown operations, huge lengths, empty file, ...), never a crash.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

#include "host_sim/lib/trace_format.hpp"

namespace {

using imu_sim::parse_trace;

const std::string kValid = "imu-trace 1\n"
                           "@device: mpu6050\n"
                           "@licence: CC0-1.0\n"
                           "# a comment line\n"
                           "\n"
                           "0.000000 0x68 wr 75 68 ok\n"
                           "0.000100 0x68 w 6B80 - ok # reset\n"
                           "0.1 0x68 wr 6B - addr_nack\n"
                           "0.100001 - recover - - ok\n"
                           "0.2 0x52 r - 757F774F82 ok\n"
                           "17.885545 0x00 r - 10 malformed # sigrok glitch\n";

TEST(TraceFormat, ParsesEveryFieldOfAValidTrace) {
    const auto r = parse_trace(kValid, "v.trace");
    ASSERT_TRUE(r.trace) << r.error;
    const auto& t = *r.trace;
    EXPECT_EQ(t.meta("device").value_or(""), "mpu6050");
    ASSERT_EQ(t.records.size(), 6u);
    EXPECT_EQ(t.records[0].line, 6);
    EXPECT_EQ(t.records[0].op, hal::host::TraceOp::WriteRead);
    EXPECT_EQ(t.records[0].rx, std::vector<std::uint8_t>{0x68});
    EXPECT_EQ(t.records[1].t_us, 100u);
    EXPECT_EQ(t.records[1].tx, (std::vector<std::uint8_t>{0x6B, 0x80}));
    EXPECT_EQ(t.records[1].comment, "reset");
    EXPECT_EQ(t.records[2].t_us, 100'000u);
    EXPECT_EQ(t.records[2].status, hal::host::TraceStatus::failed(hal::I2cError::AddressNack));
    EXPECT_EQ(t.records[3].op, hal::host::TraceOp::Recover);
    EXPECT_EQ(t.records[4].address, 0x52);
    EXPECT_EQ(t.records[4].rx.size(), 5u);
    EXPECT_EQ(t.records[5].t_us, 17'885'545u);
    EXPECT_EQ(t.records[5].status.kind, hal::host::TraceStatus::Kind::Malformed);
}

TEST(TraceFormat, WriterOutputParsesBackToTheSameText) {
    const auto r = parse_trace(kValid, "v");
    ASSERT_TRUE(r.trace);
    const std::string text = imu_sim::format_trace(*r.trace);
    const auto again = parse_trace(text, "w");
    ASSERT_TRUE(again.trace) << again.error;
    EXPECT_EQ(imu_sim::format_trace(*again.trace), text);
    EXPECT_NE(text.find("0.100000 0x68 wr 6B - addr_nack\n"), std::string::npos) << text;
}

struct Bad {
    const char* name;
    std::string text;
    std::string message; // the whole expected error
};

class TraceFormatRejects : public ::testing::TestWithParam<Bad> {};

TEST_P(TraceFormatRejects, WithNameLineAndWhatWasExpected) {
    const auto r = parse_trace(GetParam().text, "t.trace");
    ASSERT_FALSE(r.trace);
    EXPECT_EQ(r.error, GetParam().message);
}

const std::string H = "imu-trace 1\n";

INSTANTIATE_TEST_SUITE_P(
    Malformed, TraceFormatRejects,
    ::testing::Values(
        Bad{"EmptyFile", "",
            "t.trace:1: expected the header line 'imu-trace 1', found end of file"},
        Bad{"NoHeader", "0.0 0x68 wr 75 68 ok\n",
            "t.trace:1: expected the header line 'imu-trace 1', found '0.0 0x68 wr 75 68 ok'"},
        Bad{"FutureVersion", "imu-trace 2\n", "t.trace:1: expected trace version 1, found '2'"},
        Bad{"TruncatedLine", H + "0.0 0x68 wr 75\n",
            "t.trace:2: expected 6 fields 'TIME ADDR OP TX RX STATUS', found 4 fields"},
        Bad{"TruncatedHex", H + "0.0 0x68 wr 75 6 ok\n",
            "t.trace:2: expected bytes read as pairs of hex digits or '-', found '6' (odd number "
            "of digits)"},
        Bad{"BadHexDigit", H + "0.0 0x68 w 6BZ0 - ok\n",
            "t.trace:2: expected bytes written as hex digits, found '6BZ0' (bad digit at column "
            "3)"},
        Bad{"UnknownOp", H + "0.0 0x68 rw 75 68 ok\n",
            "t.trace:2: expected an operation w, wr, r or recover, found 'rw'"},
        Bad{"UnknownStatus", H + "0.0 0x68 wr 75 68 fine\n",
            "t.trace:2: expected a status ok, addr_nack, data_nack, timeout, bus_busy, arb_lost, "
            "unsupported, malformed, found 'fine'"},
        Bad{"HugeLength", H + "0.0 0x68 wr 74 " + std::string(2 * 4097, 'A') + " ok\n",
            "t.trace:2: expected bytes read of at most 4096 bytes, found 4097 bytes"},
        Bad{"HugeLine", H + std::string(20000, ' ') + "\n",
            "t.trace:2: expected a line of at most 9216 characters, found 20000"},
        Bad{"EightBitAddress", H + "0.0 0xD0 wr 75 68 ok\n",
            "t.trace:2: expected a 7-bit address 0x00..0x7F, found '0xD0'"},
        Bad{"DecimalAddress", H + "0.0 104 wr 75 68 ok\n",
            "t.trace:2: expected a 7-bit address 0x00..0x7F, found '104'"},
        Bad{"BadTime", H + "1e3 0x68 wr 75 68 ok\n",
            "t.trace:2: expected a time in seconds with at most 6 decimals (e.g. 0.012500), found "
            "'1e3'"},
        Bad{"NanosecondTime", H + "0.0000001 0x68 wr 75 68 ok\n",
            "t.trace:2: expected a time in seconds with at most 6 decimals (e.g. 0.012500), found "
            "'0.0000001'"},
        Bad{"TimeBackwards", H + "1.0 0x68 wr 75 68 ok\n0.5 0x68 wr 75 68 ok\n",
            "t.trace:3: expected a time not before the previous transaction's, found '0.5'"},
        Bad{"MetadataAfterData", H + "0.0 0x68 wr 75 68 ok\n@device: x\n",
            "t.trace:3: expected metadata before the first transaction, found '@device: x'"},
        Bad{"BadMetadataKey", H + "@Device: x\n",
            "t.trace:2: expected metadata as '@key: value' (key in a-z 0-9 _), found '@Device: x'"},
        Bad{"WriteWithReadBytes", H + "0.0 0x68 w 6B00 01 ok\n",
            "t.trace:2: expected a write with '-' read, found tx 6B00 rx 01"},
        Bad{"SuccessfulReadWithoutBytes", H + "0.0 0x68 wr 75 - ok\n",
            "t.trace:2: expected bytes read for a successful read, found rx -"},
        Bad{"FailedReadWithBytes", H + "0.0 0x68 wr 75 68 timeout\n",
            "t.trace:2: expected '-' read for a failed read, found rx 68"},
        Bad{"RecoverWithAddress", H + "0.0 0x68 recover - - ok\n",
            "t.trace:2: expected '-' as the address of a recover line, found '0x68'"},
        Bad{"NulByte", H + std::string("0.0 0x68 wr 75 68 ok\0\n", 22),
            "t.trace:2: expected text, found a NUL byte"}),
    [](const ::testing::TestParamInfo<Bad>& p) { return std::string(p.param.name); });

TEST(TraceFormat, RandomCorruptionNeverCrashesAndAlwaysLocatesTheProblem) {
    const std::uint32_t seed = 4242;
    std::printf("seed %u\n", seed);
    std::mt19937 rng{seed};
    const std::string alphabet = "0123456789abcdefxX .-#@:\n\t\r\x01\xff";
    int rejected = 0;
    for (int i = 0; i < 3000; ++i) {
        std::string text = kValid;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits; ++e) {
            const std::size_t at = rng() % text.size();
            switch (rng() % 3) {
            case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
            case 1: text.erase(at, 1 + rng() % 8); break;
            default: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
            }
            if (text.empty()) {
                text = "x";
            }
        }
        const auto r = parse_trace(text, "fuzz");
        if (!r.trace) {
            ++rejected;
            ASSERT_EQ(r.error.rfind("fuzz:", 0), 0u) << r.error;
            ASSERT_NE(r.error.find(": expected "), std::string::npos) << r.error;
        }
    }
    EXPECT_GT(rejected, 1000);
}

TEST(TraceFormat, LoadReportsAMissingFile) {
    const auto r = imu_sim::load_trace("/nonexistent/x.trace");
    ASSERT_FALSE(r.trace);
    EXPECT_EQ(r.error.rfind("/nonexistent/x.trace: cannot open", 0), 0u);
}

TEST(TraceFormat, SavedFileLoadsBack) {
    const auto r = parse_trace(kValid, "v");
    ASSERT_TRUE(r.trace);
    const std::string path = ::testing::TempDir() + "saved.trace";
    std::string error;
    ASSERT_TRUE(imu_sim::save_trace(path, *r.trace, error)) << error;
    const auto back = imu_sim::load_trace(path);
    ASSERT_TRUE(back.trace) << back.error;
    EXPECT_EQ(back.trace->records.size(), 6u);
}

} // namespace
