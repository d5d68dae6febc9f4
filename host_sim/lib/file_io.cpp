#include "host_sim/lib/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace imu_sim::io {
namespace {

namespace fs = std::filesystem;

// Temporary files of uncommitted outputs, for the signal handler: fixed storage, because a
// handler may only call async-signal-safe functions (unlink) on data it can read as it is.
constexpr std::size_t kMaxTemps = 16;
constexpr std::size_t kMaxPath = 4096;
std::array<std::array<char, kMaxPath>, kMaxTemps> g_temps{};
std::array<volatile std::sig_atomic_t, kMaxTemps> g_temp_used{};

void register_temp(const std::string& path) {
    if (path.size() >= kMaxPath) {
        return;
    }
    for (std::size_t i = 0; i < kMaxTemps; ++i) {
        if (g_temp_used[i] == 0) {
            std::memcpy(g_temps[i].data(), path.c_str(), path.size() + 1);
            g_temp_used[i] = 1;
            return;
        }
    }
}

void unregister_temp(const std::string& path) {
    for (std::size_t i = 0; i < kMaxTemps; ++i) {
        if (g_temp_used[i] != 0 && path == g_temps[i].data()) {
            g_temp_used[i] = 0;
        }
    }
}

extern "C" void remove_temps_and_exit(int signal) {
    for (std::size_t i = 0; i < kMaxTemps; ++i) {
        if (g_temp_used[i] != 0) {
            ::unlink(g_temps[i].data());
        }
    }
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

constexpr std::string_view kBom = "\xEF\xBB\xBF";

bool ends_with(const std::string& s, std::string_view suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

mode_t new_file_mode() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return static_cast<mode_t>(0666 & ~mask);
}

} // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if ((u >= 0x20U && u < 0x7FU) || u == '\t') {
            out += c;
        } else {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02X", u);
            out += hex;
        }
    }
    return out;
}

bool is_stdout(const std::string& path) {
    return path == "-" || path == "/dev/stdout" || path == "/dev/fd/1" || path == "/proc/self/fd/1";
}

std::string os_error(const std::string& path, const char* what) {
    return path + ": " + what + ": " + std::strerror(errno);
}

bool read_text(const std::string& path, std::string& text, std::string& error,
               std::size_t max_bytes) {
    text.clear();
    const bool from_stdin = path == "-";
    const int fd = from_stdin ? ::dup(STDIN_FILENO) : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    const std::string name = from_stdin ? "<stdin>" : path;
    if (fd < 0) {
        error = os_error(name, "cannot open");
        return false;
    }
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        ::close(fd);
        error = name + ": cannot read: it is a directory";
        return false;
    }
    gzFile gz = ::gzdopen(fd, "rb");
    if (gz == nullptr) {
        ::close(fd);
        error = name + ": cannot read: out of memory";
        return false;
    }
    ::gzbuffer(gz, 1 << 17);
    char buffer[1 << 16];
    int n = 0;
    while ((n = ::gzread(gz, buffer, sizeof buffer)) > 0) {
        text.append(buffer, static_cast<std::size_t>(n));
        if (text.size() > max_bytes) {
            ::gzclose(gz);
            error = name + ": expected at most " + std::to_string(max_bytes >> 20) +
                    " MiB of data, the file holds more";
            return false;
        }
    }
    int code = Z_OK;
    const char* message = ::gzerror(gz, &code);
    const std::string reason = code == Z_ERRNO ? std::strerror(errno) : message;
    const long long offset = static_cast<long long>(::gzoffset(gz));
    ::gzclose(gz);
    if (n < 0 || (code != Z_OK && code != Z_STREAM_END)) {
        error = name + ": " +
                (code == Z_ERRNO
                     ? "read failed"
                     : "truncated or corrupt gzip stream at byte " + std::to_string(offset)) +
                " (after " + std::to_string(text.size()) + " bytes of data): " + reason;
        return false;
    }
    if (text.compare(0, kBom.size(), kBom) == 0) {
        text.erase(0, kBom.size());
    }
    return true;
}

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        const bool last = end == std::string::npos;
        if (last) {
            end = text.size();
        }
        std::size_t stop = end;
        if (stop > start && text[stop - 1] == '\r') {
            --stop;
        }
        lines.emplace_back(text, start, stop - start);
        start = end + 1;
    }
    return lines;
}

bool same_file(const std::string& a, const std::string& b) {
    if (a.empty() || b.empty() || a == "-" || b == "-") {
        return false;
    }
    struct stat sa {};
    struct stat sb {};
    const bool a_exists = ::stat(a.c_str(), &sa) == 0;
    const bool b_exists = ::stat(b.c_str(), &sb) == 0;
    if (a_exists && b_exists) {
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    }
    std::error_code ec_a;
    std::error_code ec_b;
    const fs::path pa = fs::weakly_canonical(fs::absolute(a, ec_a), ec_a);
    const fs::path pb = fs::weakly_canonical(fs::absolute(b, ec_b), ec_b);
    return !ec_a && !ec_b && pa == pb;
}

bool check_distinct(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
                    std::string& error) {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const std::string& out = outputs[i];
        if (out.empty() || is_stdout(out)) {
            continue;
        }
        for (const std::string& in : inputs) {
            if (same_file(in, out)) {
                error = out + ": is also an input" + (in == out ? "" : " (" + in + ")") +
                        ": refusing to overwrite an input; write the output to another file";
                return false;
            }
        }
        for (std::size_t k = i + 1; k < outputs.size(); ++k) {
            if (!outputs[k].empty() && same_file(out, outputs[k])) {
                error = out + " and " + outputs[k] +
                        " are the same file: give each output its own name";
                return false;
            }
        }
    }
    return true;
}

std::optional<Output> Output::open(const std::string& path, std::string& error) {
    Output out;
    out.path_ = path;
    if (is_stdout(path)) {
        out.to_stdout_ = true;
        out.file_ = stdout;
        struct stat st {};
        out.interactive_ = ::isatty(STDOUT_FILENO) != 0 ||
                           (::fstat(STDOUT_FILENO, &st) == 0 && S_ISFIFO(st.st_mode));
        return out;
    }
    const bool gzip = ends_with(path, ".gz");
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    int fd = -1;
    if (exists && !S_ISREG(st.st_mode)) {
        // A device, FIFO or terminal: nothing to replace, so written in place.
        if (S_ISDIR(st.st_mode)) {
            error = path + ": cannot write: it is a directory";
            return std::nullopt;
        }
        fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd < 0) {
            error = os_error(path, "cannot open for writing");
            return std::nullopt;
        }
        out.interactive_ = S_ISFIFO(st.st_mode) || ::isatty(fd) != 0;
    } else {
        // Through a symbolic link the file it points to is replaced, and the link is kept.
        std::error_code ec;
        const fs::path target =
            fs::is_symlink(path, ec) ? fs::weakly_canonical(path, ec) : fs::path(path);
        out.final_ = ec ? path : target.string();
        const fs::path folder = fs::path(out.final_).parent_path();
        std::string temp = (folder.empty() ? std::string(".") : folder.string()) + "/." +
                           fs::path(out.final_).filename().string() + ".imu-sim-XXXXXX";
        fd = ::mkstemp(temp.data());
        if (fd < 0) {
            error = os_error(path, "cannot create a temporary file beside it");
            return std::nullopt;
        }
        out.temp_ = temp;
        register_temp(temp);
        ::fchmod(fd, exists ? static_cast<mode_t>(st.st_mode & 07777) : new_file_mode());
    }
    if (gzip) {
        // gzclose closes the descriptor: a duplicate syncs the data before the rename.
        out.sync_fd_ = out.temp_.empty() ? -1 : ::dup(fd);
        out.gz_ = ::gzdopen(fd, "wb6");
    } else {
        out.file_ = ::fdopen(fd, "wb");
    }
    if (out.gz_ == nullptr && out.file_ == nullptr) {
        ::close(fd);
        error = path + ": cannot write: out of memory";
        return std::nullopt;
    }
    return out;
}

Output::Output(Output&& other) noexcept
    : path_{std::move(other.path_)}, final_{std::move(other.final_)}, temp_{std::move(other.temp_)},
      file_{other.file_}, gz_{other.gz_}, sync_fd_{other.sync_fd_}, to_stdout_{other.to_stdout_},
      interactive_{other.interactive_}, errno_{other.errno_}, done_{other.done_} {
    other.file_ = nullptr;
    other.gz_ = nullptr;
    other.sync_fd_ = -1;
    other.temp_.clear();
    other.done_ = true;
}

Output::~Output() {
    discard();
}

void Output::discard() {
    if (done_) {
        return;
    }
    done_ = true;
    if (gz_ != nullptr) {
        ::gzclose(static_cast<gzFile>(gz_));
        gz_ = nullptr;
    }
    if (file_ != nullptr && !to_stdout_) {
        std::fclose(file_);
    }
    file_ = nullptr;
    if (sync_fd_ >= 0) {
        ::close(sync_fd_);
        sync_fd_ = -1;
    }
    if (!temp_.empty()) {
        ::unlink(temp_.c_str());
        unregister_temp(temp_);
    }
}

bool Output::write(std::string_view bytes) {
    if (errno_ != 0 || done_) {
        return false;
    }
    if (bytes.empty()) {
        return true;
    }
    errno = 0;
    if (gz_ != nullptr) {
        const int n =
            ::gzwrite(static_cast<gzFile>(gz_), bytes.data(), static_cast<unsigned>(bytes.size()));
        if (n != static_cast<int>(bytes.size())) {
            errno_ = errno != 0 ? errno : EIO;
        }
    } else if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
        errno_ = errno != 0 ? errno : EIO;
    }
    return errno_ == 0;
}

bool Output::flush() {
    if (errno_ != 0 || done_) {
        return false;
    }
    errno = 0;
    const bool ok = gz_ != nullptr ? ::gzflush(static_cast<gzFile>(gz_), Z_SYNC_FLUSH) == Z_OK
                                   : std::fflush(file_) == 0;
    if (!ok) {
        errno_ = errno != 0 ? errno : EIO;
    }
    return ok;
}

bool Output::commit(std::string& error) {
    if (done_) {
        error = path_ + ": already closed";
        return false;
    }
    const auto fail = [&](const char* what) {
        errno = errno_ != 0 ? errno_ : (errno != 0 ? errno : EIO);
        error = os_error(to_stdout_ ? "<stdout>" : path_, what);
        discard();
        return false;
    };
    if (errno_ != 0) {
        return fail("write failed");
    }
    errno = 0;
    if (to_stdout_) {
        if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
            return fail("write failed");
        }
        done_ = true;
        return true;
    }
    if (gz_ != nullptr) {
        const int code = ::gzclose(static_cast<gzFile>(gz_));
        gz_ = nullptr;
        if (code != Z_OK) {
            return fail("write failed");
        }
        if (sync_fd_ >= 0) {
            const bool synced = ::fsync(sync_fd_) == 0;
            ::close(sync_fd_);
            sync_fd_ = -1;
            if (!synced) {
                return fail("write failed");
            }
        }
    } else {
        if (std::fflush(file_) != 0 || std::ferror(file_) != 0) {
            return fail("write failed");
        }
        if (!temp_.empty() && ::fsync(::fileno(file_)) != 0) {
            return fail("write failed");
        }
        const int closed = std::fclose(file_);
        file_ = nullptr;
        if (closed != 0) {
            return fail("write failed");
        }
    }
    if (!temp_.empty()) {
        if (::rename(temp_.c_str(), final_.c_str()) != 0) {
            return fail("cannot replace the file");
        }
        unregister_temp(temp_);
        temp_.clear();
    }
    done_ = true;
    return true;
}

namespace {
std::int64_t steady_ms() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
} // namespace

PacedOutput::PacedOutput(Output out) : out_{std::move(out)}, last_flush_ms_{steady_ms()} {}

bool PacedOutput::add(std::string_view text) {
    pending_.append(text);
    if (pending_.size() < (std::size_t{1} << 16)) {
        return true;
    }
    const bool ok = out_.write(pending_);
    pending_.clear();
    return ok;
}

bool PacedOutput::flush_if_due() {
    const std::int64_t now = steady_ms();
    if (!out_.interactive() && now - last_flush_ms_ < 100) {
        return true;
    }
    last_flush_ms_ = now;
    const bool ok = out_.write(pending_) && out_.flush();
    pending_.clear();
    return ok;
}

bool PacedOutput::commit(std::string& error) {
    out_.write(pending_); // a failure is kept by the Output and reported by commit()
    pending_.clear();
    return out_.commit(error);
}

bool write_file(const std::string& path, std::string_view bytes, std::string& error) {
    auto out = Output::open(path, error);
    if (!out) {
        return false;
    }
    out->write(bytes); // a failure is kept and reported by commit()
    return out->commit(error);
}

bool finish_stdout(const std::string& command) {
    errno = 0;
    if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
        const int saved = errno != 0 ? errno : EIO;
        std::fprintf(stderr, "imu-sim %s: <stdout>: write failed: %s\n", command.c_str(),
                     std::strerror(saved));
        return false;
    }
    return true;
}

void install_signal_cleanup() {
    struct sigaction sa {};
    sa.sa_handler = remove_temps_and_exit;
    sigemptyset(&sa.sa_mask);
    for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
        sigaction(s, &sa, nullptr);
    }
    std::signal(SIGXFSZ, SIG_IGN);
}

} // namespace imu_sim::io
