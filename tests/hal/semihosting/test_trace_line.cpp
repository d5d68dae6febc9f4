// The freestanding trace-line parser of the QEMU replay bus must read every record exactly as the
// host parser does (docs/trace-format.md), or the emulated image and the host would replay
// different transactions.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "hal/semihosting/trace_line.hpp"
#include "host_sim/lib/trace_format.hpp"

namespace {
using hal::semihosting::parse_trace_line;
using hal::semihosting::TraceLineKind;
using hal::semihosting::TraceLineRecord;

TraceLineRecord parse_ok(const std::string& line) {
    TraceLineRecord r;
    const auto result = parse_trace_line(line.data(), line.size(), r);
    EXPECT_EQ(result.kind, TraceLineKind::Record) << line;
    return r;
}

TEST(TraceLine, ParsesASampleBurstRecord) {
    const auto r = parse_ok("0.215000 0x68 wr 3B 000000002000F0B0000000000000 ok # first");
    EXPECT_EQ(r.t_us, 215000U);
    EXPECT_EQ(r.address, 0x68);
    EXPECT_EQ(r.op, hal::semihosting::TraceOp::WriteRead);
    ASSERT_EQ(r.ntx, 1U);
    EXPECT_EQ(r.tx[0], 0x3B);
    ASSERT_EQ(r.nrx, 14U);
    EXPECT_EQ(r.rx[4], 0x20);
    EXPECT_EQ(r.rx[6], 0xF0);
    EXPECT_TRUE(r.ok);
}

TEST(TraceLine, ParsesWritesErrorsAndShortTimes) {
    const auto w = parse_ok("12 0x68 w 6B80 - ok");
    EXPECT_EQ(w.t_us, 12'000'000U);
    EXPECT_EQ(w.ntx, 2U);
    EXPECT_EQ(w.nrx, 0U);
    const auto nack = parse_ok("0.5 0x68 wr 75 - addr_nack");
    EXPECT_EQ(nack.t_us, 500'000U);
    EXPECT_FALSE(nack.ok);
    EXPECT_EQ(nack.error, hal::I2cError::AddressNack);
    EXPECT_TRUE(parse_ok("1.000001 0x00 r - 10 malformed").malformed);
}

TEST(TraceLine, SkipsHeaderMetadataCommentsAndBlankLines) {
    TraceLineRecord r;
    for (const std::string line : {"imu-trace 1", "@device: mpu6050", "# comment", "", "   "}) {
        EXPECT_EQ(parse_trace_line(line.data(), line.size(), r).kind, TraceLineKind::Skip) << line;
    }
}

TEST(TraceLine, RejectsWhatTheHostParserRejects) {
    TraceLineRecord r;
    for (const std::string line :
         {"0.1234567 0x68 w 6B80 - ok", "x 0x68 w 6B80 - ok", "0.1 0x80 w 00 - ok",
          "0.1 0x68 xx 00 - ok", "0.1 0x68 w 6B8 - ok", "0.1 0x68 w 6G80 - ok",
          "0.1 0x68 w 6B80 - fine", "0.1 0x68 w 6B80 - ok trailing", "0.1 0x68 w 6B80",
          "0.1 0x68"}) {
        EXPECT_EQ(parse_trace_line(line.data(), line.size(), r).kind, TraceLineKind::Invalid)
            << line;
        const auto host = imu_sim::parse_trace("imu-trace 1\n" + line + "\n", "t");
        EXPECT_FALSE(host.trace.has_value()) << "host parser accepts: " << line;
    }
}

TEST(TraceLine, AgreesWithTheHostParserOnEveryRecordOfTheBundledTraces) {
    for (const char* name : {"bringup_default.trace", "bringup_probe_nack.trace"}) {
        const std::string path = std::string(TEST_DATA_DIR) + "/traces/" + name;
        const auto host = imu_sim::load_trace(path);
        ASSERT_TRUE(host.trace.has_value()) << host.error;
        std::ifstream in(path);
        std::string line;
        std::size_t index = 0;
        while (std::getline(in, line)) {
            TraceLineRecord r;
            const auto result = parse_trace_line(line.data(), line.size(), r);
            ASSERT_NE(result.kind, TraceLineKind::Invalid) << path << ": " << line;
            if (result.kind != TraceLineKind::Record) {
                continue;
            }
            ASSERT_LT(index, host.trace->records.size());
            const auto& h = host.trace->records[index++];
            EXPECT_EQ(r.t_us, h.t_us) << line;
            EXPECT_EQ(r.address, h.address) << line;
            EXPECT_EQ(std::vector<std::uint8_t>(r.tx, r.tx + r.ntx), h.tx) << line;
            EXPECT_EQ(std::vector<std::uint8_t>(r.rx, r.rx + r.nrx), h.rx) << line;
            EXPECT_EQ(r.ok, h.status.is_ok()) << line;
        }
        EXPECT_EQ(index, host.trace->records.size()) << path;
    }
}

TEST(TraceLine, NeverReadsPastTheGivenLength) {
    // The buffer holds more than n characters: only the first n may count.
    const std::string text = "0.1 0x68 w 6B80 - ok EXTRA";
    TraceLineRecord r;
    EXPECT_EQ(parse_trace_line(text.data(), 20, r).kind, TraceLineKind::Record);
    EXPECT_EQ(parse_trace_line(text.data(), 12, r).kind, TraceLineKind::Invalid);
}

} // namespace
