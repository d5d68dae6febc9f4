// imu-sim qemu: runs the real emulated firmware image (the replay image of a QEMU board preset)
// on a trace or sample CSV and writes the decoded estimate CSV: the user-facing form of the
// test that the emulated MCU and the host replay agree bit for bit.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/decode_session.hpp"
#include "host_sim/lib/filter_replay.hpp"
#include "host_sim/lib/replay_input.hpp"
#include "host_sim/lib/trace_format.hpp"

#ifndef IMU_SIM_SOURCE_DIR
#error "IMU_SIM_SOURCE_DIR must be defined by the build"
#endif

namespace fs = std::filesystem;

namespace {

struct Board {
    const char* name;
    const char* machine;
    const char* preset;
    const char* default_filter;
};
constexpr Board kBoards[] = {
    {"netduinoplus2", "netduinoplus2", "qemu-netduinoplus2", "robust"},
    {"stm32vldiscovery", "stm32vldiscovery", "qemu-stm32vldiscovery", "robust-fixed"},
};

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) {
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
}

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser(
        "imu-sim qemu --board netduinoplus2|stm32vldiscovery TRACE|CSV -o ESTIMATE.csv",
        {{"board", '\0', true, "NAME   netduinoplus2 (float filter) or stm32vldiscovery (fixed)"},
         {"filter", '\0', true, "NAME   a filter the image carries (default: its default)"},
         {"output", 'o', true, "FILE   the decoded estimate CSV t_s,qw,qx,qy,qz"},
         {"uart-out", '\0', true, "FILE   also keep the raw UART bytes"},
         {"elf", '\0', true, "FILE   the replay image (default: build/<preset>/.../replay-fw.elf)"},
         {"timeout", '\0', true, "S      give up after S seconds (default 600)"}});
    const auto parsed = parser.parse(args);
    if (!parsed) {
        std::fprintf(stderr, "imu-sim qemu: %s\n", parser.error().c_str());
        return 2;
    }
    if (parser.help_requested()) {
        std::fputs(parser.help_text().c_str(), stdout);
        return 0;
    }
    const auto board_name = parsed->get("board");
    const auto output = parsed->get("output");
    if (!board_name || !output || parsed->positionals().size() != 1) {
        std::fprintf(stderr, "imu-sim qemu: expected --board NAME INPUT -o ESTIMATE.csv\n");
        return 2;
    }
    const Board* board = nullptr;
    for (const auto& b : kBoards) {
        if (*board_name == b.name) {
            board = &b;
        }
    }
    if (board == nullptr) {
        std::fprintf(stderr, "imu-sim qemu: unknown board '%s' (netduinoplus2, stm32vldiscovery)\n",
                     board_name->c_str());
        return 2;
    }
    const std::string elf =
        parsed->get("elf").value_or(std::string(IMU_SIM_SOURCE_DIR) + "/build/" + board->preset +
                                    "/firmware/boards/replay-fw.elf");
    if (!fs::exists(elf)) {
        std::fprintf(stderr,
                     "imu-sim qemu: %s not found: build it with `cmake --workflow "
                     "--preset %s` (or give --elf)\n",
                     elf.c_str(), board->preset);
        return 1;
    }
    const std::string filter = parsed->get("filter").value_or(board->default_filter);
    const double timeout_s =
        imu_sim::cli::parse_double(parsed->get("timeout").value_or("600")).value_or(600.0);

    const std::string& input = parsed->positionals()[0];
    const auto loaded = imu_sim::load_replay_input(input);
    if (!loaded.trace) {
        std::fprintf(stderr, "imu-sim qemu: %s\n", loaded.error.c_str());
        return 1;
    }
    // QEMU reads the trace through semihosting from a file: write the (imported) trace out.
    std::error_code ec;
    const fs::path dir =
        fs::temp_directory_path(ec) / ("imu-sim-qemu-" + std::to_string(::getpid()));
    fs::create_directories(dir, ec);
    const fs::path trace_path = dir / "input.trace";
    const fs::path uart_path = dir / "uart.bin";
    std::string error;
    if (!imu_sim::save_trace(trace_path.string(), *loaded.trace, error)) {
        std::fprintf(stderr, "imu-sim qemu: %s\n", error.c_str());
        return 1;
    }
    std::ostringstream cmd;
    cmd << "timeout " << static_cast<long>(timeout_s) << " qemu-system-arm -M " << board->machine
        << " -display none -monitor none -serial file:" << quote(uart_path.string())
        << " -semihosting-config enable=on,target=native,arg=" << quote(trace_path.string())
        << ",arg=" << quote(filter) << " -kernel " << quote(elf) << " </dev/null";
    const int status = std::system(cmd.str().c_str());
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;

    std::ifstream uart(uart_path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(uart)),
                            std::istreambuf_iterator<char>());
    auto decoded = imu_sim::decode::decode_bytes(bytes, imu_sim::decode::StreamMode::binary);
    imu_sim::use_row_times(loaded, decoded.rows);
    if (const auto keep = parsed->get("uart-out")) {
        std::ofstream(*keep, std::ios::binary) << bytes;
    }
    fs::remove_all(dir, ec);
    if (rc != 0) {
        std::fprintf(stderr, "imu-sim qemu: the firmware ended with status %d (%s)\n", rc,
                     rc == 3     ? "a transaction did not match the trace"
                     : rc == 4   ? "the sensor never came up over the trace"
                     : rc == 5   ? "the driver gave up: bus stuck after a failed recovery"
                     : rc == 2   ? "bad arguments or trace"
                     : rc == 124 ? "timed out"
                                 : "see its messages");
        return 1;
    }
    if (!imu_sim::write_estimate_csv(*output, decoded.rows, error)) {
        std::fprintf(stderr, "imu-sim qemu: %s\n", error.c_str());
        return 1;
    }
    std::fprintf(stderr, "imu-sim qemu: %s on %s: %zu estimates, %llu crc errors -> %s\n",
                 filter.c_str(), board->name, decoded.rows.size(),
                 static_cast<unsigned long long>(decoded.stats.crc_errors), output->c_str());
    return decoded.stats.crc_errors == 0 && decoded.stats.malformed == 0 ? 0 : 1;
}

const bool registered = imu_sim::register_command(
    {"qemu", "run the emulated firmware on a trace or CSV, write the decoded estimate", &run});

} // namespace
