#include "host_sim/lib/decode_session.hpp"

#include <chrono>
#include <cstdio>
#include <optional>
#include <utility>

#include "firmware/protocol/binary_frame.hpp"
#include "host_sim/lib/frame_decoder.hpp"
#include "host_sim/lib/serial_port.hpp"
#include "host_sim/lib/text_decoder.hpp"

namespace imu_sim::decode {

namespace {

/// The decoder for the chosen mode, collecting rows into a DecodeRun.
class Session {
  public:
    Session(StreamMode mode, DecodeRun& run,
            const std::function<void(const std::string&)>& on_message) {
        DecodeSinks sinks;
        sinks.sample = [&run](const DecodedSample& s) {
            run.rows.push_back(
                {static_cast<double>(s.time_us) / 1e6, s.q[0], s.q[1], s.q[2], s.q[3]});
        };
        sinks.message = on_message;
        if (mode == StreamMode::binary) {
            binary_.emplace(std::move(sinks));
        } else {
            text_.emplace(std::move(sinks));
        }
    }
    void feed(const std::uint8_t* data, std::size_t n) {
        if (binary_) {
            binary_->feed(data, n);
        } else {
            text_->feed(data, n);
        }
    }
    void finish() {
        if (binary_) {
            binary_->finish();
        } else {
            text_->finish();
        }
    }
    [[nodiscard]] const DecodeStats& stats() const {
        return binary_ ? binary_->stats() : text_->stats();
    }

  private:
    std::optional<BinaryFrameDecoder> binary_;
    std::optional<TextLineDecoder> text_;
};

constexpr std::size_t kChunk = 4096;
constexpr int kPollMs = 50; // bound on how late a stop request or deadline is noticed

/// Why reading should stop now, or nullptr to go on.
const char* stop_check(const DecodeOptions& o, const Session& session,
                       std::chrono::steady_clock::time_point start) {
    if (o.stop != nullptr && o.stop->load()) {
        return "interrupted";
    }
    if (o.max_frames && session.stats().frames >= *o.max_frames) {
        return "--count reached";
    }
    if (o.max_seconds) {
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
        if (elapsed.count() >= *o.max_seconds) {
            return "--seconds reached";
        }
    }
    return nullptr;
}

/// Feeds at most what --count still allows, byte by byte only near the limit.
void feed_limited(Session& session, const DecodeOptions& o, const std::uint8_t* data,
                  std::size_t n) {
    if (!o.max_frames) {
        session.feed(data, n);
        return;
    }
    for (std::size_t i = 0; i < n && session.stats().frames < *o.max_frames; ++i) {
        session.feed(data + i, 1);
    }
}

void read_serial(const DecodeOptions& o, Session& session, DecodeRun& run) {
    auto port = SerialPort::open(o.input, o.baud, run.error);
    if (!port) {
        return;
    }
    const auto start = std::chrono::steady_clock::now();
    std::uint8_t buf[kChunk];
    while (true) {
        if (const char* why = stop_check(o, session, start)) {
            run.stop_reason = why;
            break;
        }
        std::string ended;
        const auto got = port->read(buf, sizeof buf, kPollMs, ended);
        if (!got) {
            run.stop_reason = ended;
            break;
        }
        feed_limited(session, o, buf, *got);
    }
}

void read_file(const DecodeOptions& o, Session& session, DecodeRun& run) {
    const bool use_stdin = o.input == "-";
    std::FILE* f = use_stdin ? stdin : std::fopen(o.input.c_str(), "rb");
    if (f == nullptr) {
        run.error = o.input + ": cannot open for reading";
        return;
    }
    const auto start = std::chrono::steady_clock::now();
    std::uint8_t buf[kChunk];
    run.stop_reason = "end of file";
    while (true) {
        if (const char* why = stop_check(o, session, start)) {
            run.stop_reason = why;
            break;
        }
        const std::size_t got = std::fread(buf, 1, sizeof buf, f);
        feed_limited(session, o, buf, got);
        if (got < sizeof buf) {
            if (std::ferror(f) != 0) {
                run.error = o.input + ": read error";
            } else if (const char* why = stop_check(o, session, start)) {
                run.stop_reason = why; // e.g. --count reached in the last chunk
            }
            break;
        }
    }
    if (!use_stdin) {
        std::fclose(f);
    }
}

} // namespace

DecodeRun run_decode(const DecodeOptions& options) {
    DecodeRun run;
    Session session(options.mode, run, options.on_message);
    run.serial = options.input != "-" && is_serial_path(options.input);
    if (run.serial) {
        read_serial(options, session, run);
    } else {
        read_file(options, session, run);
    }
    if (!options.max_frames || session.stats().frames < *options.max_frames) {
        session.finish();
    }
    run.stats = session.stats();
    return run;
}

DecodeRun decode_bytes(const std::string& bytes, StreamMode mode) {
    DecodeRun run;
    if (mode == StreamMode::binary) {
        run.rows.reserve(bytes.size() / protocol::kSampleFrameSize); // a row per sample frame
    }
    Session session(mode, run, {});
    session.feed(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    session.finish();
    run.stats = session.stats();
    run.stop_reason = "end of input";
    return run;
}

std::string format_summary(const DecodeRun& run) {
    const DecodeStats& s = run.stats;
    char buf[512];
    std::snprintf(
        buf, sizeof buf,
        "frames:            %llu\n"
        "crc errors:        %llu\n"
        "malformed:         %llu\n"
        "garbage bytes:     %llu\n"
        "sequence gaps:     %llu (%llu frames lost)\n"
        "sequence restarts: %llu\n"
        "messages:          %llu\n",
        static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.crc_errors),
        static_cast<unsigned long long>(s.malformed),
        static_cast<unsigned long long>(s.garbage_bytes), static_cast<unsigned long long>(s.gaps),
        static_cast<unsigned long long>(s.frames_lost), static_cast<unsigned long long>(s.restarts),
        static_cast<unsigned long long>(s.messages));
    std::string text = buf;
    if (!s.first_problem.empty()) {
        text += "first problem:     " + s.first_problem + "\n";
    }
    if (!run.stop_reason.empty()) {
        text += "stopped:           " + run.stop_reason + "\n";
    }
    return text;
}

} // namespace imu_sim::decode
