// Every imu-sim subcommand against hostile inputs and misuses, as a careful user or a broken
// device produces them. For every case: no crash, hang or sanitizer report; the exit status is
// the one promised (0 success, 1 the work failed, 2 usage); a refusal names the file (and the
// line where there is one); the input files are byte for byte what they were; a failed run
// leaves no file behind (no partial output, no temporary file), and a successful one only the
// outputs it was asked for.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <functional>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "firmware/protocol/binary_frame.hpp"

namespace {

namespace fs = std::filesystem;
using cli_test::read_file;
using cli_test::RunOptions;
using cli_test::RunResult;
using cli_test::write_file;

const std::string kData = TEST_DATA_DIR;

/// An estimate CSV with `rows` identity rows at `rate_hz` from t0 (the times of sample_csv()).
std::string estimate_csv(int rows, double rate_hz = 200.0, double t0 = 0.0, double qw = 1.0) {
    std::string s = "t_s,qw,qx,qy,qz\n";
    for (int i = 0; i < rows; ++i) {
        char line[96];
        std::snprintf(line, sizeof line, "%.6f,%g,0,0,0\n", t0 + i / rate_hz, qw);
        s += line;
    }
    return s;
}

std::string reversed_estimate_csv(int rows) {
    std::string s = "t_s,qw,qx,qy,qz\n";
    for (int i = rows - 1; i >= 0; --i) {
        char line[96];
        std::snprintf(line, sizeof line, "%.6f,1,0,0,0\n", i / 200.0);
        s += line;
    }
    return s;
}

/// One binary sample frame, as the firmware encodes it.
std::string frame(std::uint32_t seq, std::uint32_t t_us, std::int32_t w = protocol::kQ30One,
                  std::int32_t x = 0, std::uint8_t flags = 0) {
    const protocol::Sample s{seq, t_us, {w, x, 0, 0}, flags};
    std::uint8_t out[protocol::kSampleFrameSize] = {};
    return {reinterpret_cast<const char*>(out), protocol::encode_sample_frame(s, out)};
}

std::string message_frame(const std::string& text) {
    std::uint8_t out[protocol::kMaxMessageFrameSize] = {};
    return {reinterpret_cast<const char*>(out),
            protocol::encode_message_frame(text.data(), text.size(), out)};
}

struct Case {
    std::string name;
    std::vector<std::pair<std::string, std::string>> files; ///< made in the case's folder
    std::vector<std::string> args;
    std::set<int> statuses = {};           ///< allowed exit statuses
    std::string message = {};              ///< regex stderr must match ("" = no check)
    std::vector<std::string> outputs = {}; ///< files a successful run may create
    std::function<void(const std::string& dir, RunOptions& o)> setup = {};
};

std::vector<Case> cases() {
    const std::string csv = cli_test::sample_csv(300);
    const std::string est = estimate_csv(300);
    const std::string trace = read_file(kData + "/traces/bringup_default.trace");
    const std::string stream = read_file(kData + "/protocol/stream_binary.bin");
    const auto fsize = [](long bytes) {
        return [bytes](const std::string&, RunOptions& o) { o.file_size_limit = bytes; };
    };
    const auto to_dev_full = [](const std::string&, RunOptions& o) { o.stdout_path = "/dev/full"; };
    const auto truncated_gz = [](const std::string& name, const std::string& from) {
        return [name, from](const std::string& dir, RunOptions&) {
            // The tool's own gzip output, cut at a line end's worth of bytes before its end.
            RunOptions g;
            g.cwd = dir;
            g.args = {"import", "--from", "csv", from, "-o", name};
            ASSERT_EQ(cli_test::run(g).status, 0);
            const std::string bytes = read_file(dir + "/" + name);
            write_file(dir + "/" + name, bytes.substr(0, bytes.size() - 40));
            fs::remove(dir + "/" + from);
        };
    };
    std::string bom_csv = "\xEF\xBB\xBF" + csv;
    // 20 rows, then 20 more 5000 s later: a gap longer than 2^32 us.
    const std::string gap_csv = cli_test::sample_csv(20) + [] {
        std::string rows;
        for (int i = 0; i < 20; ++i) {
            char line[96];
            std::snprintf(line, sizeof line, "%.6f,0,0,8192,-3920,0,0,0,1,0,0,0,1\n",
                          5000.0 + i / 200.0);
            rows += line;
        }
        return rows;
    }();
    std::string repeated = cli_test::sample_csv(20);
    repeated += "0.095000,1,2,8192,-3920,0,0,0,1,0,0,0,1\n"; // the last row's time again
    std::string huge_time = cli_test::sample_csv(20) + "1e308,1,2,8192,-3920,0,0,0,1,0,0,0,1\n";
    std::string far_time = cli_test::sample_csv(20) + "2e10,1,2,8192,-3920,0,0,0,1,0,0,0,1\n";
    const std::string sigrok_event = " i2c-1: ";
    const std::string sigrok_max = "18446744073709551615-18446744073709551615 i2c-1: Start\n"
                                   "18446744073709551615-18446744073709551615 i2c-1: Address "
                                   "write: 15\n18446744073709551615-18446744073709551615 i2c-1: "
                                   "ACK\n18446744073709551615-18446744073709551615 i2c-1: Stop\n";
    const std::string sigrok_swapped = "4000-4001 i2c-1: Start\n4001-4002 i2c-1: Address write: "
                                       "15\n4002-4003 i2c-1: ACK\n4003-4004 i2c-1: Stop\n"
                                       "1000-1001 i2c-1: Start\n1001-1002 i2c-1: Address write: "
                                       "15\n1002-1003 i2c-1: ACK\n1003-1004 i2c-1: Stop\n";
    return {
        // An output that is one of the inputs (same file by device and inode).
        {"import_onto_its_input",
         {{"a.csv", csv}},
         {"import", "--from", "csv", "a.csv", "-o", "a.csv"},
         {1},
         "a.csv: is also an input"},
        {"replay_onto_its_input",
         {{"a.csv", csv}},
         {"replay", "a.csv", "-o", "a.csv"},
         {1},
         "a.csv: is also an input"},
        {"replay_uart_onto_its_input",
         {{"a.csv", csv}},
         {"replay", "a.csv", "-o", "e.csv", "--uart-out", "a.csv"},
         {1},
         "a.csv: is also an input"},
        {"replay_onto_its_input_by_another_name",
         {{"a.csv", csv}},
         {"replay", "a.csv", "-o", "./sub/../a.csv"},
         {1},
         "is also an input",
         {},
         [](const std::string& dir, RunOptions&) { fs::create_directory(dir + "/sub"); }},
        {"replay_onto_a_hard_link_of_its_input",
         {{"a.csv", csv}},
         {"replay", "a.csv", "-o", "b.csv"},
         {1},
         "b.csv: is also an input \\(a.csv\\)",
         {},
         [](const std::string& dir, RunOptions&) {
             fs::create_hard_link(dir + "/a.csv", dir + "/b.csv");
         }},
        {"replay_onto_a_symlink_to_its_input",
         {{"a.csv", csv}},
         {"replay", "a.csv", "-o", "link.csv"},
         {1},
         "link.csv: is also an input",
         {},
         [](const std::string& dir, RunOptions&) {
             fs::create_symlink("a.csv", dir + "/link.csv");
         }},
        {"decode_onto_its_input",
         {{"cap.bin", stream}},
         {"decode", "cap.bin", "-o", "cap.bin"},
         {1},
         "cap.bin: is also an input"},
        {"plot_onto_its_estimate",
         {{"a.csv", csv}, {"e.csv", est}},
         {"plot", "--truth", "a.csv", "e.csv", "-o", "e.csv"},
         {1},
         "e.csv: is also an input"},
        {"qemu_onto_its_input",
         {{"a.csv", csv}},
         {"qemu", "--board", "netduinoplus2", "a.csv", "-o", "a.csv"},
         {1},
         "a.csv: is also an input"},
        {"gen_two_outputs_one_file",
         {},
         {"gen", "--scenario", "static", "--duration", "1", "-o", "x.csv", "--truth", "x.csv"},
         {1},
         "x.csv and x.csv are the same file"},
        // A failed write (ulimit -f) keeps the old file and leaves no temporary file.
        {"replay_output_over_the_size_limit",
         {{"a.csv", csv}, {"out.csv", "old\n"}},
         {"replay", "a.csv", "-o", "out.csv"},
         {1},
         "out.csv: write failed: File too large",
         {},
         fsize(2000)},
        {"replay_uart_over_the_size_limit",
         {{"a.csv", csv}, {"u.bin", "old\n"}},
         {"replay", "a.csv", "-o", "e.csv", "--uart-out", "u.bin"},
         {1},
         "u.bin: write failed: File too large",
         {},
         fsize(2000)},
        {"import_over_the_size_limit",
         {{"a.csv", csv}, {"old.trace", "old\n"}},
         {"import", "--from", "csv", "a.csv", "-o", "old.trace"},
         {1},
         "old.trace: write failed: File too large",
         {},
         fsize(2000)},
        {"gen_over_the_size_limit",
         {{"old.csv", "old\n"}},
         {"gen", "--scenario", "static", "--duration", "10", "-o", "old.csv"},
         {1},
         "old.csv: write failed: File too large",
         {},
         fsize(2000)},
        {"gen_truth_over_the_size_limit",
         {{"old.csv", "old\n"}},
         {"gen", "--scenario", "static", "--duration", "10", "-o", "x.csv.gz", "--truth",
          "old.csv"},
         {1},
         "write failed: File too large",
         {},
         fsize(20000)},
        {"decode_over_the_size_limit",
         {{"cap.bin", stream}, {"old.csv", "old\n"}},
         {"decode", "cap.bin", "-o", "old.csv"},
         {1},
         "old.csv: write failed: File too large",
         {},
         fsize(100)},
        {"plot_over_the_size_limit",
         {{"a.csv", csv}, {"e.csv", est}, {"old.svg", "old\n"}},
         {"plot", "--truth", "a.csv", "e.csv", "-o", "old.svg"},
         {1},
         "old.svg: write failed: File too large",
         {},
         fsize(2000)},
        // Standard output that cannot be written is an error, not a lost result.
        {"check_to_a_full_stdout",
         {{"t.trace", trace}},
         {"check", "t.trace"},
         {1},
         "<stdout>: write failed: No space left on device",
         {},
         to_dev_full},
        {"convert_to_a_full_stdout",
         {},
         {"convert", "--from", "quat", "--to", "euler", "1", "0", "0", "0"},
         {1},
         "<stdout>: write failed",
         {},
         to_dev_full},
        {"eval_to_a_full_stdout",
         {{"a.csv", csv}, {"e.csv", est}},
         {"eval", "--truth", "a.csv", "e.csv"},
         {1},
         "<stdout>: write failed",
         {},
         to_dev_full},
        {"decode_csv_to_a_full_stdout",
         {{"cap.bin", stream}},
         {"decode", "cap.bin", "-o", "-"},
         {1},
         "<stdout>: write failed",
         {},
         to_dev_full},
        {"replay_uart_to_dev_full",
         {{"a.csv", csv}},
         {"replay", "a.csv", "-o", "e.csv", "--uart-out", "/dev/full"},
         {1},
         "/dev/full: write failed: No space left on device"},
        // eval matches rows by time and refuses an estimate of other samples.
        {"eval_estimate_shifted_by_100_s",
         {{"a.csv", csv}, {"e.csv", estimate_csv(300, 200.0, 100.0)}},
         {"eval", "--truth", "a.csv", "e.csv"},
         {1},
         "e.csv against a.csv: estimate row 1: t_s = 100.000000 s has no truth row"},
        {"eval_estimate_in_reverse",
         {{"a.csv", csv}, {"e.csv", reversed_estimate_csv(300)}},
         {"eval", "--truth", "a.csv", "e.csv"},
         {1},
         "e.csv:3: column t_s: expected a time after the previous row's"},
        {"eval_estimate_of_another_rate",
         {{"a.csv", csv}, {"e.csv", estimate_csv(300, 285.714)}},
         {"eval", "--truth", "a.csv", "e.csv"},
         {1},
         "e.csv against a.csv: estimate row 3: t_s = 0.007000 s has no truth row within 0.002500 "
         "s"},
        {"eval_estimate_of_other_samples",
         {{"a.csv", csv}, {"e.csv", "# samples_digest: fnv1a64:0123456789abcdef:300\n" + est}},
         {"eval", "--truth", "a.csv", "e.csv"},
         {1},
         "e.csv: computed from other samples than a.csv"},
        {"plot_estimate_shifted_by_100_s",
         {{"a.csv", csv}, {"e.csv", estimate_csv(300, 200.0, 100.0)}},
         {"plot", "--truth", "a.csv", "e.csv", "-o", "p.svg"},
         {1},
         "e.csv against a.csv: estimate row 1"},
        // A truncated gzip stream is an error naming the file and the byte offset.
        {"check_truncated_gzip_trace",
         {{"a.csv", csv}},
         {"check", "t.trace.gz"},
         {1},
         "t.trace.gz: truncated or corrupt gzip stream at byte [0-9]+",
         {},
         truncated_gz("t.trace.gz", "a.csv")},
        {"replay_truncated_gzip_trace",
         {{"a.csv", csv}},
         {"replay", "t.trace.gz", "-o", "e.csv"},
         {1},
         "t.trace.gz: truncated or corrupt gzip stream at byte [0-9]+",
         {},
         truncated_gz("t.trace.gz", "a.csv")},
        // Repeated and out-of-range times are refused with the line.
        {"import_repeated_time",
         {{"r.csv", repeated}},
         {"import", "--from", "csv", "r.csv", "-o", "x.trace"},
         {1},
         "r.csv:26: column 't_s': expected a time after the previous row's"},
        {"import_time_1e308",
         {{"h.csv", huge_time}},
         {"import", "--from", "csv", "h.csv", "-o", "x.trace"},
         {1},
         "h.csv:26: column 't_s': expected a time within"},
        {"import_time_2e10",
         {{"h.csv", far_time}},
         {"import", "--from", "csv", "h.csv", "-o", "x.trace"},
         {1},
         "h.csv:26: column 't_s': expected a time within"},
        {"import_sigrok_tiny_samplerate",
         {{"s.txt", sigrok_swapped}},
         {"import", "--from", "sigrok", "s.txt", "--samplerate", "1e-9", "-o", "x.trace"},
         {2},
         "--samplerate: expected a number in"},
        {"import_sigrok_largest_sample_number",
         {{"s.txt", sigrok_max}},
         {"import", "--from", "sigrok", "s.txt", "--samplerate", "4e6", "-o", "x.trace"},
         {1},
         "s.txt:1: expected a transaction time below 1e10 s"},
        {"import_sigrok_swapped_transactions",
         {{"s.txt", sigrok_swapped}},
         {"import", "--from", "sigrok", "s.txt", "--samplerate", "4e6", "-o", "x.trace"},
         {1},
         "s.txt:5: expected a transaction that starts after the previous one"},
        // Option values.
        {"qemu_timeout_not_a_number",
         {{"a.csv", csv}},
         {"qemu", "--board", "netduinoplus2", "--timeout", "abc", "a.csv", "-o", "e.csv"},
         {2},
         "--timeout: expected a number"},
        {"qemu_timeout_negative",
         {{"a.csv", csv}},
         {"qemu", "--board", "netduinoplus2", "--timeout", "-5", "a.csv", "-o", "e.csv"},
         {2},
         "--timeout: expected a number in"},
        {"import_samplerate_not_a_number",
         {{"s.txt", sigrok_swapped}},
         {"import", "--from", "sigrok", "s.txt", "--samplerate", "abc", "-o", "x.trace"},
         {2},
         "--samplerate: expected a number"},
        {"gen_largest_seed",
         {},
         {"gen", "--scenario", "static", "--duration", "1", "--seed", "18446744073709551615", "-o",
          "x.csv"},
         {0},
         "",
         {"x.csv"}},
        {"gen_seed_beyond_64_bits",
         {},
         {"gen", "--scenario", "static", "--duration", "1", "--seed", "18446744073709551616", "-o",
          "x.csv"},
         {2},
         "--seed: expected a whole number"},
        {"gen_a_day_at_8_khz_as_a_trace",
         {},
         {"gen", "--scenario", "static", "--duration", "86400", "--rate", "8000", "-o", "x.trace"},
         {2},
         "a register trace is built in memory: at most 2000000 samples"},
        // convert.
        {"convert_minus_inf_is_a_value",
         {},
         {"convert", "--from", "quat", "--to", "euler", "-inf", "0", "0", "0"},
         {1},
         "expected 4 numbers for --from quat, got '-inf' which is not a finite number"},
        {"convert_empty_csv_field",
         {},
         {"convert", "--from", "quat", "--to", "euler"},
         {1},
         "<stdin>:1: expected 4 numbers for --from quat, found an empty field",
         {},
         [](const std::string&, RunOptions& o) { o.stdin_data = "1,,0,0,0\n"; }},
        {"convert_matrix_of_huge_numbers",
         {},
         {"convert", "--from", "matrix", "--to", "quat", "1e300", "0", "0", "0", "1e300", "0", "0",
          "0", "1e300"},
         {1},
         "matrix is not a rotation"},
        // One reader of estimate CSVs, one set of checks.
        {"plot_all_zero_quaternions",
         {{"a.csv", csv}, {"e.csv", estimate_csv(300, 200.0, 0.0, 0.0)}},
         {"plot", "--truth", "a.csv", "e.csv", "-o", "p.svg"},
         {1},
         "e.csv:2: expected a quaternion, found \\(0, 0, 0, 0\\)"},
        {"eval_all_zero_quaternions",
         {{"a.csv", csv}, {"e.csv", estimate_csv(300, 200.0, 0.0, 0.0)}},
         {"eval", "--truth", "a.csv", "e.csv"},
         {1},
         "e.csv:2: expected a quaternion, found \\(0, 0, 0, 0\\)"},
        // Messages carry the operating system's reason.
        {"eval_missing_estimate",
         {{"a.csv", csv}},
         {"eval", "--truth", "a.csv", "nope.csv"},
         {1},
         "nope.csv: cannot open: No such file or directory"},
        {"decode_missing_input",
         {},
         {"decode", "nope.bin", "-o", "e.csv"},
         {1},
         "nope.bin: cannot open for reading: No such file or directory"},
        {"replay_missing_input",
         {},
         {"replay", "nope.csv", "-o", "e.csv"},
         {1},
         "nope.csv: cannot open: No such file or directory"},
        {"check_a_folder", {}, {"check", "."}, {1}, ".: cannot read: it is a directory"},
        // A byte-order mark (as spreadsheet programs write) is accepted, on CSV and trace input.
        {"replay_csv_with_a_bom",
         {{"a.csv", bom_csv}},
         {"replay", "a.csv", "-o", "e.csv"},
         {0},
         "",
         {"e.csv"}},
        {"check_trace_with_a_bom",
         {{"t.trace", "\xEF\xBB\xBF" + trace}},
         {"check", "t.trace"},
         {0}},
        {"convert_stdin_with_a_bom",
         {},
         {"convert", "--from", "quat", "--to", "euler"},
         {0},
         "",
         {},
         [](const std::string&, RunOptions& o) {
             o.stdin_data = "\xEF\xBB\xBF"
                            "1 0 0 0\n";
         }},
        // A gap of 4999.905 s at 5 ms: 999,980 samples missed (a 32-bit clamp gave 858,992).
        {"replay_counts_a_gap_longer_than_2_32_us",
         {{"g.csv", gap_csv}},
         {"replay", "g.csv", "-o", "e.csv"},
         {0},
         "40 estimates, filter robust; 0 read errors, 999980 samples missed",
         {"e.csv"}},
        // Device text never reaches the terminal raw.
        {"decode_device_text_escaped",
         {{"cap.bin", message_frame("\x1b]0;pwned\x07\x1b[2J") + frame(1, 1000) + frame(2, 6000)}},
         {"decode", "cap.bin", "-o", "e.csv"},
         {0},
         "device: \\\\x1B\\]0;pwned\\\\x07\\\\x1B\\[2J",
         {"e.csv"}},
    };
}

/// gtest prints a parameter with this: the case's name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) {
    *os << c.name;
}

class Hostile : public ::testing::TestWithParam<Case> {};

TEST_P(Hostile, IsRefusedCleanlyOrDoneRight) {
    const Case& c = GetParam();
    const std::string dir = cli_test::fresh_dir(c.name);
    for (const auto& [name, bytes] : c.files) {
        write_file(dir + "/" + name, bytes);
    }
    RunOptions o;
    o.cwd = dir;
    o.args = c.args;
    if (c.setup) {
        c.setup(dir, o);
    }
    const auto before = cli_test::snapshot(dir);
    const RunResult r = cli_test::run(o);
    SCOPED_TRACE("imu-sim " +
                 [&] {
                     std::string a;
                     for (const auto& s : c.args) {
                         a += s + " ";
                     }
                     return a;
                 }() +
                 "\nstatus " + std::to_string(r.status) + "\nstderr: " + r.err);
    EXPECT_EQ(cli_test::basic_problems(r), "");
    EXPECT_TRUE(c.statuses.count(r.status) == 1) << "exit status " << r.status;
    if (!c.message.empty()) {
        EXPECT_TRUE(std::regex_search(r.err, std::regex(c.message)))
            << "expected /" << c.message << "/";
    }
    if (r.status != 0) {
        EXPECT_FALSE(r.err.empty()) << "a refusal must say why";
    }
    // The inputs are unchanged, and nothing is left behind but the outputs asked for.
    const auto after = cli_test::snapshot(dir);
    for (const auto& [name, hash] : before) {
        ASSERT_TRUE(after.count(name) == 1) << name << " was removed";
        EXPECT_EQ(after.at(name), hash) << name << " was changed";
    }
    for (const auto& [name, hash] : after) {
        if (before.count(name) == 0) {
            const bool allowed = r.status == 0 && std::find(c.outputs.begin(), c.outputs.end(),
                                                            name) != c.outputs.end();
            EXPECT_TRUE(allowed) << name << " left behind";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Cli, Hostile, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param) {
                             return param.param.name;
                         });

// Every subcommand: its help, and the usage errors (no arguments, an unknown option, an option
// without its value) with exit status 2 and the usage line.
TEST(EveryCommand, GivesHelpAndRefusesMisuseWithStatusTwo) {
    const std::string dir = cli_test::fresh_dir("misuse");
    for (const char* cmd :
         {"check", "convert", "decode", "eval", "gen", "import", "plot", "qemu", "replay"}) {
        SCOPED_TRACE(cmd);
        RunOptions o;
        o.cwd = dir;
        o.args = {"help", cmd};
        RunResult r = cli_test::run(o);
        EXPECT_EQ(r.status, 0);
        EXPECT_EQ(r.out.find(std::string("usage: imu-sim ") + cmd), 0U) << r.out;
        EXPECT_EQ(r.out.find("usage: usage"), std::string::npos);
        o.args = {cmd, "--help"};
        EXPECT_EQ(cli_test::run(o).out, r.out);
        for (const std::vector<std::string>& bad :
             {std::vector<std::string>{cmd}, {cmd, "--bogus"}, {cmd, "-o"}}) {
            o.args = bad;
            if (std::string(cmd) == "convert" && bad.size() == 1) {
                continue; // no options: reads stdin, which is empty here (nothing to convert)
            }
            r = cli_test::run(o);
            EXPECT_EQ(cli_test::basic_problems(r), "");
            EXPECT_EQ(r.status, 2) << bad.back() << "\n" << r.err;
            EXPECT_NE(r.err.find(std::string("usage: imu-sim ") + cmd), std::string::npos) << r.err;
        }
        EXPECT_TRUE(cli_test::snapshot(dir).empty());
    }
    RunOptions o;
    o.cwd = dir;
    o.args = {"--version"};
    const RunResult v = cli_test::run(o);
    EXPECT_EQ(v.status, 0);
    EXPECT_TRUE(std::regex_search(v.out, std::regex("^imu-sim [0-9]+\\.[0-9]+\\.[0-9]+"))) << v.out;
}

TEST(HelpText, AlignsTheOptionColumnAndNamesEveryOptionAsTyped) {
    RunOptions o;
    o.cwd = cli_test::fresh_dir("help");
    o.args = {"gen", "--help"};
    const RunResult r = cli_test::run(o);
    ASSERT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("--rate-dps DPS"), std::string::npos) << r.out;
    // The descriptions start in one column.
    std::set<std::size_t> columns;
    std::size_t start = r.out.find("options:\n");
    ASSERT_NE(start, std::string::npos);
    std::size_t pos = start + 9;
    while (pos < r.out.size()) {
        const std::size_t end = r.out.find('\n', pos);
        const std::string line = r.out.substr(pos, end - pos);
        const std::size_t gap = line.find("  ", line.find_first_not_of(' '));
        columns.insert(line.find_first_not_of(' ', gap));
        pos = end + 1;
    }
    EXPECT_EQ(columns.size(), 1U) << r.out;
}

// decode -o - writes to the standard output it inherited: `>> log` appends.
TEST(DecodeToStdout, AppendsToWhatTheShellOpened) {
    const std::string dir = cli_test::fresh_dir("append");
    write_file(dir + "/cap.bin", read_file(kData + "/protocol/stream_binary.bin"));
    write_file(dir + "/log", "header\n");
    RunOptions o;
    o.cwd = dir;
    o.args = {"decode", "cap.bin", "-o", "-"};
    o.stdout_path = dir + "/log";
    o.stdout_append = true;
    const RunResult r = cli_test::run(o);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string log = read_file(dir + "/log");
    EXPECT_EQ(log.rfind("header\nt_s,qw,qx,qy,qz,seq,flags\n", 0), 0U) << log;
    EXPECT_EQ(log.substr(7), read_file(kData + "/protocol/stream_binary_expected.csv"));
}

// replay -o - means standard output, as everywhere: no file named "-".
TEST(ReplayToStdout, WritesTheEstimateToStandardOutput) {
    const std::string dir = cli_test::fresh_dir("replay_stdout");
    write_file(dir + "/a.csv", cli_test::sample_csv(100));
    RunOptions o;
    o.cwd = dir;
    o.args = {"replay", "a.csv", "-o", "-"};
    const RunResult r = cli_test::run(o);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("t_s,qw,qx,qy,qz\n0.000000,"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir + "/-"));
}

// gen --truth NAME.gz is gzip'd, as every output ending in .gz.
TEST(GenTruth, IsGzippedUnderAGzName) {
    const std::string dir = cli_test::fresh_dir("gen_gz");
    RunOptions o;
    o.cwd = dir;
    o.args = {"gen", "--scenario", "static", "--duration", "2",       "--rest",
              "1",   "-o",         "x.csv",  "--truth",    "t.csv.gz"};
    ASSERT_EQ(cli_test::run(o).status, 0);
    const std::string bytes = read_file(dir + "/t.csv.gz");
    ASSERT_GE(bytes.size(), 2U);
    EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x1FU);
    EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0x8BU);
    // and it reads back as the truth
    o.args = {"replay", "x.csv", "-o", "e.csv"};
    ASSERT_EQ(cli_test::run(o).status, 0);
    o.args = {"eval", "--truth", "t.csv.gz", "e.csv"};
    const RunResult r = cli_test::run(o);
    EXPECT_EQ(r.status, 0) << r.err;
}

// gen streams a sample CSV: memory does not grow with the duration.
TEST(GenCsv, StreamsInConstantMemory) {
    const std::string dir = cli_test::fresh_dir("gen_stream");
    RunOptions o;
    o.cwd = dir;
    o.stdout_path = "/dev/null";
    o.args = {"gen", "--scenario", "static", "--duration", "100", "--rate", "1000", "-o", "-"};
    const RunResult small = cli_test::run(o);
    o.args = {"gen", "--scenario", "static", "--duration", "2000", "--rate", "1000", "-o", "-"};
    const RunResult big = cli_test::run(o);
    ASSERT_EQ(small.status, 0) << small.err;
    ASSERT_EQ(big.status, 0) << big.err;
    // 2 M rows in memory would be over 100 MB more than 100 k rows.
    EXPECT_LT(big.max_rss_kb - small.max_rss_kb, 20'000)
        << small.max_rss_kb << " kB vs " << big.max_rss_kb << " kB";
}

// convert scales before normalising: huge but finite input gives the right rotation.
TEST(Convert, HugeButFiniteInputGivesTheRightRotation) {
    RunOptions o;
    o.cwd = cli_test::fresh_dir("convert_huge");
    o.args = {"convert", "--from", "quat", "--to", "quat", "1e308", "1e308", "0", "0"};
    RunResult r = cli_test::run(o);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(std::regex_search(
        r.out, std::regex("^0\\.707106781186547[0-9]* 0\\.707106781186547[0-9]* 0 0\n$")))
        << r.out;
    o.args = {"convert", "--from", "quat", "--to", "euler", "1e200", "0", "0", "0"};
    r = cli_test::run(o);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "0 0 0\n");
    o.args = {"convert", "--from", "rotvec", "--to", "quat", "1e300", "0", "0"};
    r = cli_test::run(o);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
}

/// Writes `bytes` into a FIFO from a thread, in pieces `gap` apart, then keeps it open until
/// `hold` has passed (a live device that goes quiet). Writes after the reader has gone fail
/// with EPIPE (SIGPIPE is ignored: it would end the test program).
class FifoWriter {
  public:
    FifoWriter(const std::string& path, std::vector<std::string> pieces,
               std::chrono::milliseconds gap, std::chrono::milliseconds hold)
        : thread_{[=] {
              std::signal(SIGPIPE, SIG_IGN);
              const int fd = ::open(path.c_str(), O_WRONLY);
              for (const auto& p : pieces) {
                  std::size_t done = 0;
                  while (done < p.size()) {
                      const ssize_t n = ::write(fd, p.data() + done, p.size() - done);
                      if (n <= 0) {
                          break;
                      }
                      done += static_cast<std::size_t>(n);
                  }
                  std::this_thread::sleep_for(gap);
              }
              std::this_thread::sleep_for(hold);
              ::close(fd);
          }} {}
    ~FifoWriter() { thread_.join(); }
    FifoWriter(const FifoWriter&) = delete;
    FifoWriter& operator=(const FifoWriter&) = delete;

  private:
    std::thread thread_;
};

std::string frames(std::uint32_t n) {
    std::string bytes;
    for (std::uint32_t k = 0; k < n; ++k) {
        bytes += frame(k, 1000U + 5000U * k);
    }
    return bytes;
}

// Ctrl-C on a live stream: every row decoded so far is in the output, the summary is printed
// and the exit status is 0 (SIGTERM likewise).
TEST(DecodeLive, KeepsEveryRowOnCtrlCAndSigterm) {
    for (const int sig : {SIGINT, SIGTERM}) {
        SCOPED_TRACE(strsignal(sig));
        const std::string dir = cli_test::fresh_dir("decode_sigint_" + std::to_string(sig));
        const std::string fifo = dir + "/live";
        ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
        FifoWriter writer(fifo, {frames(20000)}, std::chrono::milliseconds(0),
                          std::chrono::milliseconds(2500));
        RunOptions o;
        o.cwd = dir;
        o.args = {"decode", "live", "-o", "e.csv"};
        // The signal comes from a second thread once the rows are in.
        std::thread killer;
        o.on_start = [&](int pid) {
            killer = std::thread([pid, sig] {
                std::this_thread::sleep_for(std::chrono::milliseconds(1500));
                ::kill(pid, sig);
            });
        };
        const RunResult r = cli_test::run(o);
        killer.join();
        EXPECT_EQ(cli_test::basic_problems(r), "");
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find("frames:            20000"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("stopped:           interrupted"), std::string::npos) << r.out;
        const std::string csv = read_file(dir + "/e.csv");
        EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 20001) << "rows lost";
    }
}

// --seconds and --count hold within a poll period on a slow stream (one frame a second).
TEST(DecodeLive, HonoursSecondsAndCountOnASlowStream) {
    const std::string dir = cli_test::fresh_dir("decode_slow");
    const std::string fifo = dir + "/slow";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    {
        FifoWriter writer(fifo, {frame(0, 1000), frame(1, 1001000), frame(2, 2001000)},
                          std::chrono::milliseconds(1000), std::chrono::milliseconds(0));
        RunOptions o;
        o.cwd = dir;
        o.args = {"decode", "slow", "--seconds", "1.5", "-o", "e.csv"};
        const RunResult r = cli_test::run(o);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_LT(r.seconds, 1.5 + 0.1 + 0.3) << "--seconds 1.5 took " << r.seconds << " s";
    }
    ASSERT_EQ(::unlink(fifo.c_str()), 0);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    {
        FifoWriter writer(fifo, {frame(0, 1000), frame(1, 1001000), frame(2, 2001000)},
                          std::chrono::milliseconds(1000), std::chrono::milliseconds(0));
        RunOptions o;
        o.cwd = dir;
        o.args = {"decode", "slow", "--count", "2", "-o", "e.csv"};
        const RunResult r = cli_test::run(o);
        EXPECT_EQ(r.status, 0) << r.err;
        // The second frame arrives after 1 s; the run must end right after it, not at the end.
        EXPECT_LT(r.seconds, 1.0 + 0.1 + 0.3) << "--count 2 took " << r.seconds << " s";
        EXPECT_NE(r.out.find("stopped:           --count reached"), std::string::npos) << r.out;
    }
}

// A CRC-valid frame with a wild time (a collision among corrupted frames, a reset): later rows
// are not shifted by 2^32 us, and it is counted.
TEST(DecodeTimes, AWildFrameTimeShiftsNothing) {
    const std::string dir = cli_test::fresh_dir("decode_jump");
    std::string bytes;
    for (std::uint32_t k = 0; k < 50; ++k) {
        bytes += frame(k, k == 20 ? 17U : 1'000'000U + 5000U * k);
    }
    write_file(dir + "/cap.bin", bytes);
    RunOptions o;
    o.cwd = dir;
    o.args = {"decode", "cap.bin", "-o", "e.csv"};
    const RunResult r = cli_test::run(o);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("invalid samples:   1"), std::string::npos) << r.out;
    const std::string csv = read_file(dir + "/e.csv");
    EXPECT_NE(csv.find("\n1.245000,"), std::string::npos) << "the last row's time moved";
    EXPECT_EQ(csv.find("4296."), std::string::npos) << "rows shifted by 2^32 us";
}

// The two other spellings of an option's value: -oFILE and --output=FILE.
TEST(Options, TakeAttachedValues) {
    const std::string dir = cli_test::fresh_dir("attached");
    write_file(dir + "/a.csv", cli_test::sample_csv(50));
    RunOptions o;
    o.cwd = dir;
    o.args = {"replay", "a.csv", "-oe1.csv"};
    ASSERT_EQ(cli_test::run(o).status, 0);
    o.args = {"replay", "a.csv", "--output=e2.csv"};
    ASSERT_EQ(cli_test::run(o).status, 0);
    EXPECT_EQ(read_file(dir + "/e1.csv"), read_file(dir + "/e2.csv"));
    EXPECT_NE(read_file(dir + "/e1.csv").find("t_s,qw,qx,qy,qz\n"), std::string::npos);
}

// eval --json is valid JSON whatever the file names hold (here a quote and a backslash).
TEST(EvalJson, IsValidForAnyFileName) {
    const std::string dir = cli_test::fresh_dir("json");
    const std::string truth = "tr\"ial\\x.csv";
    write_file(dir + "/" + truth, cli_test::sample_csv(300));
    write_file(dir + "/e.csv", estimate_csv(300));
    RunOptions o;
    o.cwd = dir;
    o.args = {"eval", "--truth", truth, "e.csv", "--json"};
    const RunResult r = cli_test::run(o);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto doc = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_FALSE(doc.is_discarded()) << r.out;
    EXPECT_EQ(doc["trials"][0]["trial"], "tr\"ial\\x");
    EXPECT_DOUBLE_EQ(doc["trials"][0]["incl_rmse_deg"].get<double>(), 0.0);
}

/// The netduinoplus2 replay image, when its preset has been built (toolchain/test.sh does).
std::string replay_image() {
    const std::string elf =
        std::string(PROJECT_SOURCE_DIR) + "/build/qemu-netduinoplus2/firmware/boards/replay-fw.elf";
    return fs::exists(elf) && std::system("command -v qemu-system-arm >/dev/null") == 0 ? elf : "";
}

// QEMU's option syntax never sees a folder name: a TMPDIR with a comma and a blank works, and
// --timeout 0.5 is half a second, not "no limit".
TEST(Qemu, WorksWithAnyTmpdirAndHonoursAFractionalTimeout) {
    const std::string elf = replay_image();
    if (elf.empty()) {
        GTEST_SKIP() << "the qemu-netduinoplus2 replay image or qemu-system-arm is not there "
                        "(toolchain/test.sh builds and installs them first)";
    }
    const std::string dir = cli_test::fresh_dir("qemu_tmpdir");
    fs::create_directory(dir + "/tmp, with comma");
    write_file(dir + "/a.csv", cli_test::sample_csv(200));
    RunOptions o;
    o.cwd = dir;
    o.env = {{"TMPDIR", dir + "/tmp, with comma"}};
    o.args = {"qemu", "--board", "netduinoplus2", "--elf", elf, "a.csv", "-o", "q.csv"};
    const RunResult r = cli_test::run(o);
    ASSERT_EQ(r.status, 0) << r.err;
    o.args = {"replay", "a.csv", "-o", "h.csv"};
    ASSERT_EQ(cli_test::run(o).status, 0);
    EXPECT_EQ(read_file(dir + "/q.csv"), read_file(dir + "/h.csv"));
    EXPECT_TRUE(fs::is_empty(dir + "/tmp, with comma")) << "scratch files left behind";
    // -o -: standard output carries the CSV alone (the image's console goes to stderr).
    o.args = {"qemu", "--board", "netduinoplus2", "--elf", elf, "a.csv", "-o", "-"};
    const RunResult piped = cli_test::run(o);
    ASSERT_EQ(piped.status, 0) << piped.err;
    EXPECT_EQ(piped.out, read_file(dir + "/q.csv"));
    // A recording long enough that the emulated run takes seconds.
    write_file(dir + "/long.csv", cli_test::sample_csv(40000));
    o.args = {"qemu",      "--board", "netduinoplus2", "--elf", elf,
              "--timeout", "0.5",     "long.csv",      "-o",    "l.csv"};
    const RunResult t = cli_test::run(o);
    EXPECT_EQ(t.status, 1) << t.err;
    EXPECT_NE(t.err.find("QEMU did not finish within 0.5 s"), std::string::npos) << t.err;
    EXPECT_LT(t.seconds, 5.0);
    EXPECT_FALSE(fs::exists(dir + "/l.csv"));
}

} // namespace
