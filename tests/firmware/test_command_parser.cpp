// UART command interface (firmware/app/command_parser.hpp): every command, every error, line
// endings, editing, bounded buffer, and seeded random bytes that must never break the parser.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <cstring>
#include <utility>

#include "firmware/app/command_parser.hpp"

namespace {

using app::CommandError;
using app::CommandKind;
using app::ParseEvent;

std::vector<ParseEvent> feed(app::CommandParser& p, const std::string& bytes) {
    std::vector<ParseEvent> events;
    for (char c : bytes) {
        const ParseEvent e = p.feed(static_cast<std::uint8_t>(c));
        if (e.kind != ParseEvent::Kind::None) {
            events.push_back(e);
        }
    }
    return events;
}

/// The single event a complete line gives.
ParseEvent one(const std::string& bytes) {
    app::CommandParser p;
    const auto events = feed(p, bytes);
    EXPECT_EQ(events.size(), 1U) << bytes;
    return events.empty() ? ParseEvent{ParseEvent::Kind::None, {}, {}} : events.back();
}

app::Command command(const std::string& bytes) {
    const ParseEvent e = one(bytes);
    EXPECT_EQ(e.kind, ParseEvent::Kind::Command) << bytes << " error " << app::to_string(e.error);
    return e.command;
}

CommandError error(const std::string& bytes) {
    const ParseEvent e = one(bytes);
    EXPECT_EQ(e.kind, ParseEvent::Kind::Error) << bytes;
    return e.error;
}

TEST(CommandParser, ParsesTheCommandsWithoutArguments) {
    EXPECT_EQ(command("help\n").kind, CommandKind::Help);
    EXPECT_EQ(command("?\n").kind, CommandKind::Help);
    EXPECT_EQ(command("status\n").kind, CommandKind::Status);
    EXPECT_EQ(command("reset\n").kind, CommandKind::Reset);
    const auto cal = command("cal\n");
    EXPECT_EQ(cal.kind, CommandKind::Calibrate);
    EXPECT_EQ(cal.count, 0U);
}

TEST(CommandParser, ParsesCalibrationWithASampleCount) {
    const auto c = command("calibrate 2000\n");
    EXPECT_EQ(c.kind, CommandKind::Calibrate);
    EXPECT_EQ(c.count, 2000U);
    EXPECT_EQ(error("cal 0\n"), CommandError::NumberOutOfRange);
    EXPECT_EQ(error("cal 1\n"), CommandError::NumberOutOfRange); // the driver needs two
    EXPECT_EQ(command("cal 5000\n").count, 5000U);
    EXPECT_EQ(error("cal 5001\n"), CommandError::NumberOutOfRange); // app::kMaxCalibrationSamples
    EXPECT_EQ(error("cal 12x\n"), CommandError::InvalidNumber);
}

TEST(CommandParser, ParsesBothOutputModes) {
    const auto t = command("mode text\n");
    EXPECT_EQ(t.kind, CommandKind::SetMode);
    EXPECT_EQ(t.mode, protocol::OutputMode::Text);
    EXPECT_EQ(command("MODE Binary\r\n").mode, protocol::OutputMode::Binary);
    EXPECT_EQ(error("mode hex\n"), CommandError::UnknownMode);
    EXPECT_EQ(error("mode\n"), CommandError::MissingArgument);
}

TEST(CommandParser, ParsesRateInHzAsAnExactDecimal) {
    const auto c = command("rate 12.5\n");
    EXPECT_EQ(c.kind, CommandKind::SetRateHz);
    EXPECT_EQ(c.number.mantissa, 125);
    EXPECT_EQ(c.number.decimals, 1U);
    EXPECT_EQ(c.number.to_milli(), 12500);
    EXPECT_EQ(command("rate 100\n").number.to_milli(), 100000);
    EXPECT_EQ(command("rate 0.001\n").number.to_milli(), 1);
    EXPECT_EQ(command("rate .5\n").number.to_milli(), 500);
    EXPECT_EQ(error("rate 0\n"), CommandError::NumberOutOfRange);
    EXPECT_EQ(error("rate -5\n"), CommandError::NumberOutOfRange);
    EXPECT_EQ(error("rate 0.0001\n"), CommandError::NumberOutOfRange); // rounds to 0 mHz
    EXPECT_EQ(error("rate fast\n"), CommandError::InvalidNumber);
    EXPECT_EQ(error("rate 1.2.3\n"), CommandError::InvalidNumber);
    EXPECT_EQ(error("rate 1e3\n"), CommandError::InvalidNumber);
    EXPECT_EQ(error("rate .\n"), CommandError::InvalidNumber);
    EXPECT_EQ(error("rate 1234567890\n"), CommandError::NumberOutOfRange); // 10 digits
}

TEST(CommandParser, ParsesTheDividerWithinOneTo65535) {
    const auto c = command("div 4\n");
    EXPECT_EQ(c.kind, CommandKind::SetDivider);
    EXPECT_EQ(c.count, 4U);
    EXPECT_EQ(command("divider 65535\n").count, 65535U);
    EXPECT_EQ(error("div 0\n"), CommandError::NumberOutOfRange);
    EXPECT_EQ(error("div 65536\n"), CommandError::NumberOutOfRange);
    EXPECT_EQ(error("div 99999999999999999999\n"), CommandError::NumberOutOfRange);
    // 2^32 + 1 and 2^32 + 7 would wrap to 1 and 7 in 32 bits: still out of range.
    EXPECT_EQ(error("div 4294967297\n"), CommandError::NumberOutOfRange);
    EXPECT_EQ(error("cal 4294967303\n"), CommandError::NumberOutOfRange);
    EXPECT_EQ(error("div -1\n"), CommandError::InvalidNumber);
    EXPECT_EQ(error("div 2.5\n"), CommandError::InvalidNumber);
}

TEST(CommandParser, ParsesEveryFilterByName) {
    EXPECT_EQ(command("filter classic\n").filter, app::FilterChoice::Classic);
    EXPECT_EQ(command("filter robust\n").filter, app::FilterChoice::Robust);
    EXPECT_EQ(command("filter classic-fixed\n").filter, app::FilterChoice::ClassicFixed);
    EXPECT_EQ(command("filter ROBUST-FIXED\n").filter, app::FilterChoice::RobustFixed);
    EXPECT_EQ(command("filter robust\n").kind, CommandKind::SetFilter);
    EXPECT_EQ(error("filter kalman\n"), CommandError::UnknownFilter);
    EXPECT_EQ(error("filter classic-\n"), CommandError::UnknownFilter);
}

TEST(CommandParser, ParsesTheGainAsDecimalAndFloat) {
    const auto c = command("beta 0.041\n");
    EXPECT_EQ(c.kind, CommandKind::SetBeta);
    EXPECT_EQ(c.number.mantissa, 41);
    EXPECT_EQ(c.number.decimals, 3U);
    EXPECT_FLOAT_EQ(c.number.to_float(), 0.041f);
    EXPECT_FLOAT_EQ(command("beta +2.5\n").number.to_float(), 2.5f);
    EXPECT_FLOAT_EQ(command("beta 0\n").number.to_float(), 0.0f);
    EXPECT_EQ(error("beta -0.1\n"), CommandError::NumberOutOfRange);
    EXPECT_EQ(error("beta 0.1234567890\n"), CommandError::NumberOutOfRange); // 10 decimals
}

TEST(CommandParser, ParsesEulerSequencesWithCaseChoosingTheConvention) {
    const auto on = command("euler ZYX\n");
    EXPECT_EQ(on.kind, CommandKind::SetEuler);
    EXPECT_TRUE(on.euler_enabled);
    EXPECT_EQ(on.euler_sequence, fusion::EulerSequence::ZYX);
    EXPECT_EQ(on.euler_convention, fusion::EulerConvention::Intrinsic);
    const auto ext = command("Euler xyz\n");
    EXPECT_EQ(ext.euler_sequence, fusion::EulerSequence::XYZ);
    EXPECT_EQ(ext.euler_convention, fusion::EulerConvention::Extrinsic);
    EXPECT_EQ(command("euler zxz\n").euler_sequence, fusion::EulerSequence::ZXZ);
    EXPECT_FALSE(command("euler OFF\n").euler_enabled);
    // Every one of the 12 sequences, by its own name.
    for (int k = 0; k < fusion::euler_sequence_count; ++k) {
        const auto seq = static_cast<fusion::EulerSequence>(k);
        EXPECT_EQ(
            command(std::string("euler ") + fusion::euler_sequence_name(seq) + "\n").euler_sequence,
            seq);
    }
    EXPECT_EQ(error("euler Zyx\n"), CommandError::InvalidEulerSequence); // mixed case
    EXPECT_EQ(error("euler zzx\n"), CommandError::InvalidEulerSequence);
    EXPECT_EQ(error("euler zy\n"), CommandError::InvalidEulerSequence);
    EXPECT_EQ(error("euler abc\n"), CommandError::InvalidEulerSequence);
}

TEST(CommandParser, ReportsUnknownCommandsAndArgumentCountErrors) {
    EXPECT_EQ(error("launch\n"), CommandError::UnknownCommand);
    EXPECT_EQ(error("statusx\n"), CommandError::UnknownCommand);
    EXPECT_EQ(error("status now\n"), CommandError::TooManyArguments);
    EXPECT_EQ(error("mode text binary\n"), CommandError::TooManyArguments);
    EXPECT_EQ(error("a b c d\n"), CommandError::TooManyArguments);
    EXPECT_EQ(error("filter\n"), CommandError::MissingArgument);
    EXPECT_EQ(error("beta\n"), CommandError::MissingArgument);
    EXPECT_EQ(error("rate\n"), CommandError::MissingArgument);
    EXPECT_EQ(error("div\n"), CommandError::MissingArgument);
    EXPECT_EQ(error("euler\n"), CommandError::MissingArgument);
}

TEST(CommandParser, AcceptsCrLfAndCrLfAsOneLineEach) {
    app::CommandParser p;
    const auto events = feed(p, "status\rreset\nhelp\r\nstatus\n\r\n\n");
    ASSERT_EQ(events.size(), 4U);
    EXPECT_EQ(events[0].command.kind, CommandKind::Status);
    EXPECT_EQ(events[1].command.kind, CommandKind::Reset);
    EXPECT_EQ(events[2].command.kind, CommandKind::Help);
    EXPECT_EQ(events[3].command.kind, CommandKind::Status);
}

TEST(CommandParser, IgnoresBlankLinesAndExtraSpacesAndTabs) {
    app::CommandParser p;
    EXPECT_TRUE(feed(p, "   \n\t\n").empty());
    EXPECT_EQ(command("  \tmode   binary \t \n").mode, protocol::OutputMode::Binary);
}

TEST(CommandParser, AppliesBackspaceAndDelete) {
    EXPECT_EQ(command("statux\bs\n").kind, CommandKind::Status);
    EXPECT_EQ(command("resett\x7f\n").kind, CommandKind::Reset);
    EXPECT_EQ(command("\b\b\bhelp\n").kind, CommandKind::Help); // nothing to erase: harmless
}

TEST(CommandParser, RejectsALineWithControlOrNonAsciiBytes) {
    EXPECT_EQ(error(std::string("sta\x01tus\n")), CommandError::NonPrintable);
    EXPECT_EQ(error(std::string("status\xC3\xA9\n")), CommandError::NonPrintable);
    EXPECT_EQ(error(std::string("status\0\n", 8)), CommandError::NonPrintable);
}

TEST(CommandParser, ReportsAnOverlongLineOnceAndRecoversAtTheNextNewline) {
    app::CommandParser p;
    const std::string longest(app::kCommandLineCapacity, 'a');
    auto events = feed(p, longest + "\n");
    ASSERT_EQ(events.size(), 1U);
    EXPECT_EQ(events[0].error, CommandError::UnknownCommand); // exactly full still parses
    events = feed(p, std::string(1000, 'x') + "status\n" + "status\n");
    ASSERT_EQ(events.size(), 2U);
    EXPECT_EQ(events[0].kind, ParseEvent::Kind::Error);
    EXPECT_EQ(events[0].error, CommandError::LineTooLong);
    EXPECT_EQ(events[1].kind, ParseEvent::Kind::Command);
    EXPECT_EQ(events[1].command.kind, CommandKind::Status);
    const std::string just_over = "status" + std::string(app::kCommandLineCapacity - 5, ' ');
    EXPECT_EQ(error(just_over + "\n"), CommandError::LineTooLong);
}

TEST(CommandParser, ClearDropsAPartialLine) {
    app::CommandParser p;
    feed(p, "garb");
    p.clear();
    const auto events = feed(p, "status\n");
    ASSERT_EQ(events.size(), 1U);
    EXPECT_EQ(events[0].command.kind, CommandKind::Status);
}

TEST(CommandParser, SurvivesRandomBytesAndAlwaysRecoversAtTheNextNewline) {
    const unsigned seed = 0xC0FFEEU;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng{seed};
    std::uniform_int_distribution<int> byte{0, 255};
    std::uniform_int_distribution<int> length{0, 300};
    const std::string words =
        "help status mode text binary rate div filter beta cal euler ZYX 0.5 ";
    std::uniform_int_distribution<std::size_t> pick{0, words.size() - 1};
    app::CommandParser p;
    for (int round = 0; round < 3000; ++round) {
        // Random bytes, sometimes biased towards command words and line ends.
        const int n = length(rng);
        std::size_t newlines = 0;
        std::size_t events = 0;
        for (int i = 0; i < n; ++i) {
            std::uint8_t b = static_cast<std::uint8_t>(byte(rng));
            if (round % 3 == 0) {
                b = static_cast<std::uint8_t>(words[pick(rng)]);
            } else if (round % 3 == 1 && b < 16) {
                b = b < 8 ? '\n' : '\r';
            }
            newlines += (b == '\n' || b == '\r') ? 1U : 0U;
            const ParseEvent e = p.feed(b);
            if (e.kind != ParseEvent::Kind::None) {
                ++events;
            }
        }
        ASSERT_LE(events, newlines) << "round " << round; // at most one event per line end
        const auto after = feed(p, "\nstatus\n");
        ASSERT_FALSE(after.empty()) << "round " << round;
        ASSERT_EQ(after.back().kind, ParseEvent::Kind::Command) << "round " << round;
        ASSERT_EQ(after.back().command.kind, CommandKind::Status) << "round " << round;
    }
}

TEST(CommandErrors, HaveAReplyTextEach) {
    for (int e = 0; e <= static_cast<int>(CommandError::UnknownCalibrationValue); ++e) {
        const std::string text = app::to_string(static_cast<CommandError>(e));
        EXPECT_FALSE(text.empty());
        EXPECT_NE(text, "error") << e;
    }
}

TEST(CommandHelp, NamesEveryCommandWord) {
    std::string help;
    for (const char* line : app::kCommandHelp) {
        help += std::string{" "} + line + " ";
    }
    for (const auto& w : app::detail::kCommandWords) {
        if (std::string{w.name} != "?") {
            EXPECT_NE(help.find(std::string{" "} + w.name + " "), std::string::npos) << w.name;
        }
    }
    for (const auto& w : app::detail::kCalibrateWords) {
        EXPECT_NE(help.find(std::string{" cal "} + w.name + " "), std::string::npos) << w.name;
    }
}

TEST(CommandParser, CalSetsOneValueByItsKey) {
    const std::pair<const char*, std::uint32_t> keys[] = {
        {"ao0", 0},  {"ao2", 2},  {"ag00", 3},  {"ag01", 4},  {"ag22", 11},
        {"go0", 12}, {"GO2", 14}, {"gg00", 15}, {"gg21", 22}, {"gg22", 23},
    };
    for (const auto& [key, index] : keys) {
        const std::string line = std::string("cal ") + key + " -16801234";
        const auto r = app::parse_command_line(line.c_str(), line.size());
        ASSERT_TRUE(r.ok()) << line;
        EXPECT_EQ(r.value().kind, CommandKind::CalSet);
        EXPECT_EQ(r.value().count, index) << key;
        EXPECT_EQ(r.value().number.mantissa, -16801234);
    }
    for (const char* bad :
         {"cal ao3 1", "cal ag03 1", "cal xo0 1", "cal a 1", "cal ago0 1", "cal six 1"}) {
        const auto r = app::parse_command_line(bad, std::strlen(bad));
        ASSERT_FALSE(r.ok()) << bad;
        EXPECT_EQ(r.error(), CommandError::UnknownCalibrationValue) << bad;
    }
    EXPECT_EQ(app::parse_command_line("cal ao0 1.5", 11).error(), CommandError::InvalidNumber);
    EXPECT_EQ(app::parse_command_line("cal ao0 x", 9).error(), CommandError::InvalidNumber);
}

TEST(CommandParser, CalTakesACountOrOneOfItsWords) {
    const std::pair<const char*, CommandKind> cases[] = {
        {"cal", CommandKind::Calibrate},          {"cal 300", CommandKind::Calibrate},
        {"CAL SIX", CommandKind::CalSix},         {"cal stop", CommandKind::CalStop},
        {"calibrate show", CommandKind::CalShow}, {"cal save", CommandKind::CalSave},
        {"cal erase", CommandKind::CalErase},     {"cal chip", CommandKind::CalChip},
    };
    for (const auto& [line, kind] : cases) {
        const auto r = app::parse_command_line(line, std::strlen(line));
        ASSERT_TRUE(r.ok()) << line;
        EXPECT_EQ(r.value().kind, kind) << line;
    }
    EXPECT_EQ(app::parse_command_line("cal 300", 7).value().count, 300U);
    const auto bad = app::parse_command_line("cal sixx", 8);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error(), CommandError::InvalidNumber);
    EXPECT_EQ(app::parse_command_line("cal save now", 12).error(),
              CommandError::UnknownCalibrationValue);
    EXPECT_EQ(app::parse_command_line("cal ao0 1 2", 11).error(), CommandError::TooManyArguments);
}

} // namespace
