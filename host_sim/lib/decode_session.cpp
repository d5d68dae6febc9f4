#include "host_sim/lib/decode_session.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <optional>
#include <utility>

#include "firmware/protocol/binary_frame.hpp"
#include "host_sim/lib/file_io.hpp"
#include "host_sim/lib/serial_port.hpp"

namespace imu_sim::decode {

StreamDecoder::StreamDecoder(StreamMode mode, DecodeRun& run, const DecodeOptions& options) {
    DecodeSinks sinks;
    const auto& on_row = options.on_row;
    sinks.sample = [&run, on_row](const DecodedSample& s) {
        const EstimateRow row{static_cast<double>(s.time_us) / 1e6, s.q[0], s.q[1], s.q[2], s.q[3]};
        if (on_row) {
            on_row(row);
        } else {
            run.rows.push_back(row);
        }
    };
    sinks.message = options.on_message;
    if (mode == StreamMode::Binary) {
        binary_.emplace(std::move(sinks));
    } else {
        text_.emplace(std::move(sinks));
    }
}

void StreamDecoder::feed(const std::uint8_t* data, std::size_t n) {
    if (binary_) {
        binary_->feed(data, n);
    } else {
        text_->feed(data, n);
    }
}

void StreamDecoder::finish() {
    if (binary_) {
        binary_->finish();
    } else {
        text_->finish();
    }
}

const DecodeStats& StreamDecoder::stats() const {
    return binary_ ? binary_->stats() : text_->stats();
}

namespace {

constexpr std::size_t kChunk = 4096;
constexpr int kPollMs = 50; // bound on how late a stop request or deadline is noticed

/// Why reading should stop now, or nullptr to go on.
const char* stop_check(const DecodeOptions& o, const StreamDecoder& session,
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
void feed_limited(StreamDecoder& session, const DecodeOptions& o, const std::uint8_t* data,
                  std::size_t n) {
    if (!o.max_frames) {
        session.feed(data, n);
        return;
    }
    for (std::size_t i = 0; i < n && session.stats().frames < *o.max_frames; ++i) {
        session.feed(data + i, 1);
    }
}

void read_serial(const DecodeOptions& o, StreamDecoder& session, DecodeRun& run) {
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
        if (o.on_idle) {
            o.on_idle();
        }
    }
}

void read_stream(const DecodeOptions& o, StreamDecoder& session, DecodeRun& run) {
    const bool use_stdin = o.input == "-";
    const std::string name = use_stdin ? "<stdin>" : o.input;
    // A FIFO's open waits for a writer; Ctrl-C interrupts it (EINTR: no SA_RESTART).
    const int fd = use_stdin ? STDIN_FILENO : ::open(o.input.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        if (errno == EINTR) {
            run.stop_reason = "interrupted";
            return;
        }
        run.error = io::os_error(name, "cannot open for reading");
        return;
    }
    const auto start = std::chrono::steady_clock::now();
    std::uint8_t buf[kChunk];
    while (true) {
        if (const char* why = stop_check(o, session, start)) {
            run.stop_reason = why;
            break;
        }
        const PolledRead got = poll_read(fd, buf, sizeof buf, kPollMs);
        if (got.kind == PolledRead::Kind::End) {
            run.stop_reason = "end of file";
            break;
        }
        if (got.kind == PolledRead::Kind::Error) {
            errno = got.error;
            run.error = io::os_error(name, "read failed");
            break;
        }
        feed_limited(session, o, buf, got.bytes);
        if (o.on_idle) {
            o.on_idle();
        }
    }
    if (!use_stdin) {
        ::close(fd);
    }
}

} // namespace

DecodeRun run_decode(const DecodeOptions& options) {
    DecodeRun run;
    StreamDecoder session(options.mode, run, options);
    run.serial = options.input != "-" && is_serial_path(options.input);
    if (run.serial) {
        read_serial(options, session, run);
    } else {
        read_stream(options, session, run);
    }
    if (!options.max_frames || session.stats().frames < *options.max_frames) {
        session.finish();
    }
    run.stats = session.stats();
    return run;
}

DecodeRun decode_bytes(const std::string& bytes, StreamMode mode) {
    DecodeRun run;
    if (mode == StreamMode::Binary) {
        run.rows.reserve(bytes.size() / protocol::kSampleFrameSize); // a row per sample frame
    }
    StreamDecoder session(mode, run, DecodeOptions{});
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
        "time jumps:        %llu\n"
        "invalid samples:   %llu\n"
        "messages:          %llu\n",
        static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.crc_errors),
        static_cast<unsigned long long>(s.malformed),
        static_cast<unsigned long long>(s.garbage_bytes), static_cast<unsigned long long>(s.gaps),
        static_cast<unsigned long long>(s.frames_lost), static_cast<unsigned long long>(s.restarts),
        static_cast<unsigned long long>(s.time_jumps), static_cast<unsigned long long>(s.invalid),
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
