#pragma once
// Files in and out of imu-sim, with the guarantees every command gives:
//  - an input is read whole or not at all: a truncated or corrupt gzip stream is an error that
//    names the file and the byte offset, never a shorter valid file; a UTF-8 byte-order mark at
//    the start is dropped;
//  - an output never destroys anything: "-" is the inherited standard output (never reopened,
//    so `>>` appends and a header written before survives); any other path is written to a
//    temporary file in the same folder, flushed, synced and checked, then renamed over the
//    target; on any failure the temporary file is removed and the old file is kept. A path that
//    exists and is not a regular file (/dev/null, a FIFO, a terminal) is written in place;
//  - an output that is one of the inputs (same device and inode, or the same path for files
//    not yet created) is refused before anything is opened for writing.
// Messages are `path: what: the operating system's reason`.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace imu_sim::io {

/// Text from a file or a device made safe to print: every byte that is not printable ASCII or a
/// tab (control characters, escape sequences, a byte-order mark, bytes >= 0x7F) becomes `\xNN`,
/// so nothing read can retitle, recolour or clear a terminal, or hide in a message.
std::string printable(std::string_view text);

/// "-" and the names of the process's own standard output.
[[nodiscard]] bool is_stdout(const std::string& path);

/// `path: what: strerror(errno)`.
[[nodiscard]] std::string os_error(const std::string& path, const char* what);

/// Reads all of `path` ("-" = standard input), plain or gzip'd, into `text`, without a leading
/// UTF-8 byte-order mark. False with `error` set when it cannot be opened or read, when a gzip
/// stream is truncated or corrupt, or when it holds more than `max_bytes`.
bool read_text(const std::string& path, std::string& text, std::string& error,
               std::size_t max_bytes = std::size_t{1} << 30);

/// The lines of `text` without their '\n' or "\r\n".
std::vector<std::string> split_lines(const std::string& text);

/// True when a and b name the same file: both exist with the same device and inode, or they do
/// not both exist and their absolute normalised paths are equal. "-" is never a file.
[[nodiscard]] bool same_file(const std::string& a, const std::string& b);

/// Refuses (false, `error` set) when an output is one of the inputs or two outputs are the same
/// file, before anything is opened for writing. Empty strings and "-" are ignored.
bool check_distinct(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
                    std::string& error);

/// One output file (see the top of this file). Move-only; the destructor of an output that was
/// not committed removes its temporary file and leaves the target as it was.
class Output {
  public:
    /// Opens `path`; a path ending in ".gz" is gzip'd (level 6).
    static std::optional<Output> open(const std::string& path, std::string& error);

    Output(Output&& other) noexcept;
    Output& operator=(Output&&) = delete;
    Output(const Output&) = delete;
    Output& operator=(const Output&) = delete;
    ~Output();

    /// Appends bytes; false once any write has failed (the reason is kept for commit()).
    bool write(std::string_view bytes);
    /// Pushes buffered bytes to the file (for live outputs); false on failure.
    bool flush();
    /// Flushes, syncs, closes and renames into place. False with `error` on any failure, in
    /// which case the target is untouched.
    bool commit(std::string& error);

    [[nodiscard]] const std::string& path() const { return path_; }
    [[nodiscard]] bool to_stdout() const { return to_stdout_; }
    /// True when writes go to a terminal or a pipe (outputs flushed row by row).
    [[nodiscard]] bool interactive() const { return interactive_; }

  private:
    Output() = default;
    void discard();

    std::string path_;  ///< the target as given
    std::string final_; ///< where the temporary file is renamed to (symlinks resolved)
    std::string temp_;  ///< the temporary file, empty when writing in place
    std::FILE* file_ = nullptr;
    void* gz_ = nullptr; ///< gzFile when gzip'd
    int sync_fd_ = -1;   ///< a duplicate of a gzip'd temporary file's descriptor, for fsync
    bool to_stdout_ = false;
    bool interactive_ = false;
    int errno_ = 0; ///< the first write error
    bool done_ = false;
};

/// A live output (decode's rows as they come): text gathered and written in blocks, flushed at
/// once to a terminal or pipe and at least every 100 ms to a file.
class PacedOutput {
  public:
    explicit PacedOutput(Output out);

    /// Adds text; writes a block once 64 KiB have gathered. False once a write has failed.
    bool add(std::string_view text);
    /// Writes and flushes what has gathered when the output is interactive or 100 ms have
    /// passed since the last flush.
    bool flush_if_due();
    /// Writes the rest and completes the file (Output::commit).
    bool commit(std::string& error);
    [[nodiscard]] bool to_stdout() const { return out_.to_stdout(); }

  private:
    Output out_;
    std::string pending_;
    std::int64_t last_flush_ms_ = 0;
};

/// Writes `bytes` to `path` through an Output. False with `error` on failure.
bool write_file(const std::string& path, std::string_view bytes, std::string& error);

/// Flushes standard output and reports a failure (a full disk, /dev/full, a closed pipe) as
/// `imu-sim NAME: <stdout>: write failed: reason`. Returns false on failure.
bool finish_stdout(const std::string& command);

/// Installed once by main(): SIGINT, SIGTERM and SIGHUP remove every temporary file of an
/// uncommitted Output before the process ends; SIGXFSZ is ignored, so that a file-size limit
/// (ulimit -f) is a write error the command reports, not a silent kill.
void install_signal_cleanup();

} // namespace imu_sim::io
