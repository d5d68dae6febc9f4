// imu-sim view: serves the viewer page (host_sim/viewer/, embedded at build time) on loopback
// and streams decoded rows to it as server-sent events (GET /events, docs/viewer.md), for
// browsers without Web Serial or a board on another machine's port. With a PORT (a serial
// port, FIFO or stdin) the rows are streamed live as imu-sim decode decodes them; with a
// CAPTURE (a regular file) it is decoded once and replayed to each page that connects, paced
// by the device's time (--speed). With neither, only the page is served (it reads a board over
// Web Serial itself, or a capture dropped on it). Ctrl-C ends it with exit status 0.
#include <pthread.h>
#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/decode_session.hpp"
#include "host_sim/lib/http_server.hpp"
#include "host_sim/lib/serial_port.hpp"
#include "host_sim/viewer_assets.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};

extern "C" void on_view_signal(int /*signal*/) {
    g_stop.store(true);
}

/// Events are queued for a replay client only while it has less than this waiting.
constexpr std::size_t kReplayBacklog = 256U << 10U;
/// A replay waits at most this long between two rows (a device pause, a restart's jump back).
constexpr double kMaxReplayGapS = 1.0;

std::string row_json(const imu_sim::EstimateRow& r) {
    char buf[160];
    std::snprintf(buf, sizeof buf, R"({"t_s":%.6f,"q":[%.17g,%.17g,%.17g,%.17g]})", r.t_s, r.qw,
                  r.qx, r.qy, r.qz);
    return buf;
}

/// A live row: the sample's own sequence and flags, and the decoder's counters so far.
std::string sample_json(const imu_sim::decode::DecodedSample& d,
                        const imu_sim::decode::DecodeStats& s) {
    char buf[320];
    std::snprintf(
        buf, sizeof buf,
        R"({"t_s":%.6f,"q":[%.17g,%.17g,%.17g,%.17g],"seq":%u,"flags":%u,)"
        R"("frames":%llu,"crc_errors":%llu,"malformed":%llu,"gaps":%llu})",
        static_cast<double>(d.time_us) / 1e6, d.q[0], d.q[1], d.q[2], d.q[3],
        static_cast<unsigned>(d.sequence), static_cast<unsigned>(d.flags),
        static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.crc_errors),
        static_cast<unsigned long long>(s.malformed), static_cast<unsigned long long>(s.gaps));
    return buf;
}

std::string end_json(const imu_sim::decode::DecodeRun& run) {
    const imu_sim::decode::DecodeStats& s = run.stats;
    const nlohmann::json j = {{"stopped", run.stop_reason},
                              {"error", run.error},
                              {"frames", s.frames},
                              {"crc_errors", s.crc_errors},
                              {"malformed", s.malformed},
                              {"garbage_bytes", s.garbage_bytes},
                              {"gaps", s.gaps},
                              {"frames_lost", s.frames_lost},
                              {"restarts", s.restarts},
                              {"time_jumps", s.time_jumps},
                              {"invalid", s.invalid},
                              {"messages", s.messages},
                              {"first_problem", s.first_problem}};
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string hello_json(const std::string& source, const std::string& mode, bool live,
                       std::size_t rows) {
    nlohmann::json j = {{"source", source}, {"mode", mode}, {"live", live}};
    if (!live) {
        j["rows"] = rows;
    }
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

struct Settings {
    std::string input; ///< empty: the page only
    std::string mode = "auto";
    unsigned baud = 115200;
    double speed = 1.0;
    double seconds = 0.0; ///< 0: until Ctrl-C
};

bool time_is_up(const Settings& s, Clock::time_point start) {
    return s.seconds > 0.0 &&
           std::chrono::duration<double>(Clock::now() - start).count() >= s.seconds;
}

/// A CAPTURE: decoded once, then replayed from its first row to every client that connects.
int serve_capture(imu_sim::http::Server& server, const Settings& s,
                  const imu_sim::decode::DecodeRun& run, Clock::time_point start) {
    // Each row's replay time: the device's time steps, with pauses and jumps back bounded.
    std::vector<double> at_s(run.rows.size(), 0.0);
    for (std::size_t i = 1; i < run.rows.size(); ++i) {
        const double step = run.rows[i].t_s - run.rows[i - 1].t_s;
        at_s[i] = at_s[i - 1] + std::clamp(step, 0.0, kMaxReplayGapS);
    }
    struct Cursor {
        std::size_t next = 0;
        Clock::time_point start;
        bool ended = false;
    };
    std::map<imu_sim::http::Server::ClientId, Cursor> cursors;
    const std::string hello = hello_json(s.input, s.mode, false, run.rows.size());
    const std::string end = end_json(run);
    server.on_subscribe = [&](imu_sim::http::Server::ClientId id) {
        if (server.send_event(id, "hello", hello)) {
            cursors[id] = Cursor{0, Clock::now(), false};
        }
    };
    while (!g_stop.load() && !time_is_up(s, start)) {
        server.poll(10);
        const Clock::time_point now = Clock::now();
        for (auto it = cursors.begin(); it != cursors.end();) {
            Cursor& c = it->second;
            const double due_s = std::chrono::duration<double>(now - c.start).count() * s.speed;
            while (c.next < run.rows.size() && at_s[c.next] <= due_s &&
                   server.backlog(it->first).value_or(kReplayBacklog) < kReplayBacklog &&
                   server.send_event(it->first, "row", row_json(run.rows[c.next]))) {
                ++c.next;
            }
            if (c.next == run.rows.size() && !c.ended) {
                c.ended = server.send_event(it->first, "end", end);
            }
            it = server.backlog(it->first) ? std::next(it) : cursors.erase(it);
        }
    }
    return 0;
}

/// What the decoding thread hands to the serving thread: events in order, then the run.
struct LiveQueue {
    std::mutex mutex;
    std::deque<std::pair<const char*, std::string>> events;
    bool done = false;
    imu_sim::decode::DecodeRun run;
};

/// At most this many events wait for the serving thread (it takes them every 10 ms).
constexpr std::size_t kMaxQueuedEvents = 100'000;

/// A PORT: decoded live on a thread of its own (opening a FIFO waits for its writer, a port
/// may block), each row sent to every client as it comes; the page stays served after the
/// input ends, until Ctrl-C. The signals go to the decoding thread while it runs, so that
/// Ctrl-C interrupts its open() or read() as it does in imu-sim decode.
int serve_live(imu_sim::http::Server& server, const imu_sim::cli::Parser& parser, const Settings& s,
               Clock::time_point start) {
    const std::string hello = hello_json(s.input, s.mode, true, 0);
    server.on_subscribe = [&](imu_sim::http::Server::ClientId id) {
        (void)server.send_event(id, "hello", hello);
    };
    auto queue = std::make_shared<LiveQueue>();
    const auto push = [queue](const char* name, std::string data) {
        const std::lock_guard<std::mutex> lock(queue->mutex);
        if (queue->events.size() == kMaxQueuedEvents) {
            queue->events.pop_front();
        }
        queue->events.emplace_back(name, std::move(data));
    };
    imu_sim::decode::DecodeOptions options;
    options.input = s.input;
    options.mode = imu_sim::decode::stream_mode(s.mode);
    options.baud = s.baud;
    options.stop = &g_stop;
    if (s.seconds > 0.0) {
        options.max_seconds = s.seconds;
    }
    options.on_sample = [push](const imu_sim::decode::DecodedSample& sample,
                               const imu_sim::decode::DecodeStats& stats) {
        push("row", sample_json(sample, stats));
    };
    options.on_message = [push](const std::string& text) {
        push("message", nlohmann::json{{"text", text}}.dump());
    };
    std::thread decoder([queue, options]() {
        imu_sim::decode::DecodeRun run = imu_sim::decode::run_decode(options);
        const std::lock_guard<std::mutex> lock(queue->mutex);
        queue->run = std::move(run);
        queue->done = true;
    });
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
        sigaddset(&stop_signals, sig);
    }
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    bool done = false;
    while (!done) {
        server.poll(10);
        std::deque<std::pair<const char*, std::string>> events;
        {
            const std::lock_guard<std::mutex> lock(queue->mutex);
            events.swap(queue->events);
            done = queue->done;
        }
        for (const auto& [name, data] : events) {
            server.broadcast(name, data);
        }
    }
    decoder.join();
    pthread_sigmask(SIG_UNBLOCK, &stop_signals, nullptr);
    const imu_sim::decode::DecodeRun& run = queue->run;
    server.broadcast("end", end_json(run));
    if (!run.error.empty()) {
        server.poll(50); // the end event, if a page is there to read it
        return parser.failure(run.error);
    }
    if (g_stop.load()) {
        return 0;
    }
    std::printf("view: %s ended (%s): %llu rows; serving the page until Ctrl-C\n", s.input.c_str(),
                run.stop_reason.c_str(), static_cast<unsigned long long>(run.stats.frames));
    std::fflush(stdout);
    while (!g_stop.load() && !time_is_up(s, start)) {
        server.poll(100);
    }
    return 0;
}

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser(
        "view", "view [PORT|CAPTURE] [--port N] [--listen ADDR] [options]",
        {{"port", '\0', "N", "TCP port to serve on (default 0: any free port)"},
         {"listen", '\0', "ADDR",
          "IPv4 address to listen on (default 127.0.0.1: this machine "
          "only)"},
         {"mode", '\0', "MODE", "auto (default: told from the stream), binary or text"},
         {"baud", '\0', "B", "serial baud rate (default 115200)"},
         {"speed", '\0', "X", "CAPTURE replay speed, 0.01..1000 (default 1: real time)"},
         {"seconds", '\0', "S", "stop after S seconds (default: at Ctrl-C)"}},
        "Serves the viewer page and prints its URL. PORT (a serial port, FIFO or '-') is\n"
        "decoded live and each row streamed to the page (GET /events, server-sent events);\n"
        "a CAPTURE (a file) is decoded once and replayed to each page that connects. With\n"
        "neither, the page reads a board over Web Serial or a capture dropped on it.\n"
        "Ctrl-C ends it (exit status 0).");
    int exit_code = 0;
    const auto parsed = parser.parse_or_exit(args, exit_code);
    if (!parsed) {
        return exit_code;
    }
    if (parsed->positionals().size() > 1) {
        return parser.usage_error("expected at most one PORT or CAPTURE");
    }
    Settings s;
    std::string error;
    long long port = 0;
    long long baud = s.baud;
    std::string listen = "127.0.0.1";
    if (parsed->has("listen")) {
        listen = *parsed->get("listen");
    }
    if (!imu_sim::cli::get_integer(*parsed, "port", port, error, 0, 65535) ||
        !imu_sim::cli::get_choice(*parsed, "mode", s.mode, {"auto", "binary", "text"}, error) ||
        !imu_sim::cli::get_integer(*parsed, "baud", baud, error, 1, 4'000'000) ||
        !imu_sim::cli::get_number(*parsed, "speed", s.speed, error, 0.01, 1000.0) ||
        !imu_sim::cli::get_number(*parsed, "seconds", s.seconds, error, 1e-3, 1e9)) {
        return parser.usage_error(error);
    }
    if (const auto why = imu_sim::baud_error(baud)) {
        return parser.usage_error(*why);
    }
    s.baud = static_cast<unsigned>(baud);
    if (!parsed->positionals().empty()) {
        s.input = parsed->positionals()[0];
    }
    struct stat st {};
    const bool capture =
        !s.input.empty() && ::stat(s.input.c_str(), &st) == 0 && S_ISREG(st.st_mode);
    imu_sim::decode::DecodeRun decoded;
    if (capture) {
        imu_sim::decode::DecodeOptions options;
        options.input = s.input;
        options.mode = imu_sim::decode::stream_mode(s.mode);
        decoded = imu_sim::decode::run_decode(options);
        if (!decoded.error.empty()) {
            return parser.failure(decoded.error);
        }
        if (decoded.rows.empty()) {
            return parser.failure(s.input + ": no valid " +
                                  (s.mode == "auto" ? std::string("binary or text") : s.mode) +
                                  " samples found");
        }
        s.mode = to_string(decoded.mode); // what the page is told
    }

    imu_sim::http::Server server;
    if (!server.open(
            listen, static_cast<std::uint16_t>(port),
            [](const std::string& name) { return imu_sim::viewer::find_file(name); }, error)) {
        return parser.failure(error);
    }
    server.enable_events(!s.input.empty());
    g_stop.store(false);
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
        std::signal(sig, on_view_signal); // poll() returns at once with EINTR; the loops stop
    }
    std::printf("view: http://%s:%u/\n", listen.c_str(), static_cast<unsigned>(server.port()));
    if (capture) {
        std::printf("view: replaying %s (%s, %zu rows) to each page that connects\n",
                    s.input.c_str(), s.mode.c_str(), decoded.rows.size());
    } else if (!s.input.empty()) {
        std::printf("view: streaming %s (%s) live\n", s.input.c_str(), s.mode.c_str());
    }
    std::fflush(stdout);
    const Clock::time_point start = Clock::now();
    if (capture) {
        return serve_capture(server, s, decoded, start);
    }
    if (!s.input.empty()) {
        return serve_live(server, parser, s, start);
    }
    while (!g_stop.load() && !time_is_up(s, start)) {
        server.poll(100);
    }
    return 0;
}

const bool registered = imu_sim::register_command(
    {"view", "serve the 3D viewer page on 127.0.0.1 and stream a port or capture to it", &run});

} // namespace
