#pragma once
// A small HTTP/1.1 server for `imu-sim view` over POSIX sockets: serves the viewer page's files
// from a lookup (the copy embedded at build time) and a server-sent event stream at /events.
// One thread, non-blocking sockets and one poll(): the caller runs poll() in its own loop (a
// replay's pacing, or the decoder's idle callback), so nothing here blocks longer than the
// timeout it is given. Bounded: at most kMaxConnections at once, request heads of at most
// http::kMaxRequestHead bytes, read within kRequestTimeoutMs, and at most kMaxBacklog bytes
// queued per client (an event stream client that falls further behind is disconnected; its
// EventSource reconnects). Each response closes its connection, but the event stream.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace imu_sim::http {

inline constexpr std::size_t kMaxConnections = 32;
inline constexpr std::size_t kMaxBacklog = 4U << 20U;
inline constexpr std::int64_t kRequestTimeoutMs = 10'000;

class Server {
  public:
    using ClientId = std::uint64_t;
    /// The bytes of a page file by name ("index.html", "vendor/three.module.min.js"), or nullopt.
    using FileLookup = std::function<std::optional<std::string_view>(const std::string& name)>;

    Server() = default;
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;
    ~Server();

    /// Listens on `address` (an IPv4 address, e.g. "127.0.0.1") and `port` (0: the system
    /// picks one). False with `error` naming the address when it cannot.
    [[nodiscard]] bool open(const std::string& address, std::uint16_t port, FileLookup files,
                            std::string& error);
    /// The port listened on (the one the system picked for port 0).
    [[nodiscard]] std::uint16_t port() const { return port_; }

    /// Waits at most `timeout_ms` for the sockets, then accepts, reads requests, answers them
    /// and writes what the clients take. Returns early on a signal.
    void poll(int timeout_ms);

    /// Whether GET /events is served (else 404, e.g. when there is nothing to stream).
    void enable_events(bool on) { events_enabled_ = on; }
    /// Called for each new /events client once its response head is queued.
    std::function<void(ClientId)> on_subscribe;

    /// Queues `event: NAME` / `data: DATA` (one line of data) for one client. False when the
    /// client is gone or the event would take its backlog past kMaxBacklog (nothing queued).
    bool send_event(ClientId id, std::string_view name, std::string_view data);
    /// Queues an event for every /events client; a client whose backlog would pass
    /// kMaxBacklog is disconnected.
    void broadcast(std::string_view name, std::string_view data);
    /// Bytes queued for a client and not yet sent; nullopt when it is gone.
    [[nodiscard]] std::optional<std::size_t> backlog(ClientId id) const;
    /// The /events clients connected now.
    [[nodiscard]] std::vector<ClientId> subscribers() const;

  private:
    struct Connection {
        int fd = -1;
        ClientId id = 0;
        std::string in;
        std::string out;
        std::size_t sent = 0; ///< bytes of `out` already written
        bool events = false;
        bool answered = false; ///< the response is queued: close once it is written
        std::int64_t deadline_ms = 0;
        bool closed = false;
    };

    void accept_all();
    void read_from(Connection& c);
    void write_to(Connection& c);
    void answer(Connection& c);
    void respond(Connection& c, int status, std::string_view type, std::string_view body,
                 bool head);
    Connection* find(ClientId id);
    [[nodiscard]] const Connection* find(ClientId id) const;

    int listen_fd_ = -1;
    std::uint16_t port_ = 0;
    FileLookup files_;
    bool events_enabled_ = false;
    std::vector<Connection> connections_;
    ClientId next_id_ = 1;
};

/// One server-sent event as it goes on the wire: `event: NAME\ndata: DATA\n\n`. Line breaks
/// in DATA are replaced by spaces (the stream's data is one line of JSON).
std::string format_event(std::string_view name, std::string_view data);

} // namespace imu_sim::http
