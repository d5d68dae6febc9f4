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
#include "host_sim/lib/frame_decoder.hpp"
#include "host_sim/lib/serial_port.hpp"
#include "host_sim/lib/text_decoder.hpp"

namespace imu_sim::decode {

namespace {
std::size_t held_index(StreamMode m) {
    return m == StreamMode::Binary ? 0 : 1;
}
} // namespace

StreamDecoder::StreamDecoder(StreamMode mode, DecodeRun& run, const DecodeOptions& options,
                             bool keep_both)
    : run_{run}, options_{options}, keep_both_{keep_both && mode == StreamMode::Auto} {
    if (mode != StreamMode::Text) {
        binary_.emplace(sinks(StreamMode::Binary));
    }
    if (mode != StreamMode::Binary) {
        text_.emplace(sinks(StreamMode::Text));
    }
    if (mode != StreamMode::Auto) {
        decided_ = mode;
    }
}

void StreamDecoder::feed(const std::uint8_t* data, std::size_t n) {
    if (binary_ && (keep_both_ || decided_ != StreamMode::Text)) {
        binary_->feed(data, n);
    }
    if (text_ && (keep_both_ || decided_ != StreamMode::Binary)) {
        text_->feed(data, n);
    }
}

void StreamDecoder::finish() {
    if (binary_ && decided_ != StreamMode::Text) {
        binary_->finish();
    }
    if (text_ && decided_ != StreamMode::Binary) {
        text_->finish();
    }
    resolve();
}

void StreamDecoder::resolve() {
    if (decided_ != StreamMode::Auto) {
        return;
    }
    if (!held_[0].empty() && held_[1].empty()) {
        decide(StreamMode::Binary);
    } else if (held_[0].empty() && !held_[1].empty()) {
        decide(StreamMode::Text);
    }
}

const DecodeStats& StreamDecoder::stats() const {
    if (decided_ == StreamMode::Text || !binary_) {
        return text_->stats();
    }
    return binary_->stats();
}

DecodeSinks StreamDecoder::sinks(StreamMode own) {
    DecodeSinks s;
    s.sample = [this, own](const DecodedSample& sample) {
        if (decided_ == StreamMode::Auto) {
            decide(own);
        }
        if (decided_ == own) {
            deliver(sample);
        }
    };
    s.message = [this, own](const std::string& text) {
        if (decided_ == own || keep_both_) {
            if (options_.on_message) {
                options_.on_message(text);
            }
        } else if (decided_ == StreamMode::Auto) {
            held_[held_index(own)].push_back(text);
        }
    };
    return s;
}

void StreamDecoder::decide(StreamMode m) {
    decided_ = m;
    for (const std::string& text : held_[held_index(m)]) {
        if (options_.on_message) {
            options_.on_message(text);
        }
    }
    held_[0].clear();
    held_[1].clear();
}

void StreamDecoder::deliver(const DecodedSample& s) {
    if (options_.on_sample) {
        options_.on_sample(s, stats());
    }
    const EstimateRow row{static_cast<double>(s.time_us) / 1e6, s.q[0], s.q[1], s.q[2], s.q[3]};
    if (options_.on_row) {
        options_.on_row(row);
    } else if (!options_.on_sample) {
        run_.rows.push_back(row);
    }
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

/// A device's reply to a command: the application's "ok: ...", "error: ..." or "status: ...".
bool is_reply(const std::string& text) {
    return text.rfind("ok", 0) == 0 || text.rfind("error", 0) == 0 || text.rfind("status", 0) == 0;
}

/// Sends each command and waits for its reply, each with decoders of its own that read both
/// modes (a reply may come in the mode the command has just set). False when the port failed, or
/// before decoding when a command got no reply or was refused.
bool send_commands(const DecodeOptions& o, SerialPort& port, DecodeRun& run) {
    std::uint8_t buf[kChunk];
    for (const std::string& line : o.commands) {
        CommandReply reply{line, {}, false, false};
        DecodeOptions wait;
        wait.on_message = [&](const std::string& text) {
            reply.replies.push_back(text);
            if (!reply.answered && is_reply(text)) {
                reply.answered = true;
                reply.refused = text.rfind("error", 0) == 0;
            }
            if (o.on_message) {
                o.on_message(text);
            }
        };
        DecodeRun scratch;
        StreamDecoder session(StreamMode::Auto, scratch, wait, true);
        const std::string bytes = line + "\r\n";
        std::string error;
        if (!port.write(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), 1000,
                        error)) {
            run.error = o.input;
            run.error.append(": sending '").append(line).append("': ").append(error);
            return false;
        }
        const auto deadline =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(o.command_timeout_s);
        while (!reply.answered && std::chrono::steady_clock::now() < deadline &&
               (o.stop == nullptr || !o.stop->load())) {
            const auto got = port.read(buf, sizeof buf, kPollMs, error);
            if (!got) {
                run.error = o.input;
                run.error.append(": waiting for the reply to '").append(line).append("': ");
                run.error += error;
                return false;
            }
            session.feed(buf, *got);
        }
        run.commands.push_back(reply);
        if (!o.commands_only && (!reply.answered || reply.refused)) {
            run.stop_reason = "a command failed";
            return false; // decoding after a refused setting would record the wrong stream
        }
    }
    return true;
}

void read_serial(const DecodeOptions& o, StreamDecoder& session, DecodeRun& run) {
    auto port = SerialPort::open(o.input, o.baud, run.error);
    if (!port) {
        return;
    }
    if (!send_commands(o, *port, run)) {
        return;
    }
    if (o.commands_only) {
        run.stop_reason = "commands sent";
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

const char* to_string(StreamMode mode) {
    switch (mode) {
    case StreamMode::Binary: return "binary";
    case StreamMode::Text: return "text";
    case StreamMode::Auto: return "auto";
    }
    return "auto";
}

StreamMode stream_mode(const std::string& name) {
    return name == "text"     ? StreamMode::Text
           : name == "binary" ? StreamMode::Binary
                              : StreamMode::Auto;
}

DecodeRun run_decode(const DecodeOptions& options) {
    DecodeRun run;
    StreamDecoder session(options.mode, run, options);
    run.serial = options.input != "-" && is_serial_path(options.input);
    if (!options.commands.empty() && !run.serial) {
        run.error = options.input + ": commands can only be sent to a serial port";
        return run;
    }
    if (run.serial) {
        read_serial(options, session, run);
    } else {
        read_stream(options, session, run);
    }
    if (!options.max_frames || session.stats().frames < *options.max_frames) {
        session.finish();
    }
    run.stats = session.stats();
    run.mode = session.mode();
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
    run.mode = session.mode();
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
