#include "host_sim/lib/http_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <utility>

#include "host_sim/lib/http_request.hpp"

namespace imu_sim::http {

namespace {

std::int64_t now_ms() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// Where the head of a request ends (after the blank line), or npos.
std::size_t head_end(const std::string& in) {
    const std::size_t crlf = in.find("\r\n\r\n");
    if (crlf != std::string::npos) {
        return crlf + 4U;
    }
    const std::size_t lf = in.find("\n\n");
    return lf == std::string::npos ? std::string::npos : lf + 2U;
}

} // namespace

std::string format_event(std::string_view name, std::string_view data) {
    std::string out;
    out.reserve(name.size() + data.size() + 16U);
    out += "event: ";
    out += name;
    out += "\ndata: ";
    for (const char c : data) {
        out += (c == '\n' || c == '\r') ? ' ' : c;
    }
    out += "\n\n";
    return out;
}

Server::~Server() {
    for (Connection& c : connections_) {
        ::close(c.fd);
    }
    if (listen_fd_ >= 0) {
        ::close(listen_fd_);
    }
}

bool Server::open(const std::string& address, std::uint16_t port, FileLookup files,
                  std::string& error) {
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(port);
    if (inet_pton(AF_INET, address.c_str(), &sa.sin_addr) != 1) {
        error = "--listen: expected an IPv4 address such as 127.0.0.1, got '" + address + "'";
        return false;
    }
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) {
        error = std::string("socket: ") + std::strerror(errno);
        return false;
    }
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr* const as_addr = static_cast<sockaddr*>(static_cast<void*>(&sa));
    if (::bind(fd, as_addr, sizeof sa) != 0 || ::listen(fd, 16) != 0) {
        error = address + ":" + std::to_string(port) + ": " + std::strerror(errno);
        ::close(fd);
        return false;
    }
    socklen_t len = sizeof sa;
    ::getsockname(fd, as_addr, &len);
    listen_fd_ = fd;
    port_ = ntohs(sa.sin_port);
    files_ = std::move(files);
    return true;
}

void Server::poll(int timeout_ms) {
    std::vector<pollfd> fds;
    fds.reserve(connections_.size() + 1U);
    const bool room = connections_.size() < kMaxConnections;
    fds.push_back({listen_fd_, static_cast<short>(room ? POLLIN : 0), 0});
    for (const Connection& c : connections_) {
        short want = POLLIN; // a request, or an event client hanging up
        if (c.sent < c.out.size()) {
            want = static_cast<short>(want | POLLOUT);
        }
        fds.push_back({c.fd, want, 0});
    }
    if (::poll(fds.data(), fds.size(), timeout_ms) < 0) {
        return; // EINTR: the caller looks at its stop flag
    }
    const std::int64_t now = now_ms();
    for (std::size_t i = 0; i < connections_.size(); ++i) {
        Connection& c = connections_[i];
        const short got = fds[i + 1U].revents;
        if ((got & (POLLIN | POLLHUP | POLLERR)) != 0) {
            read_from(c);
        }
        if (!c.closed && (got & POLLOUT) != 0) {
            write_to(c);
        }
        if (!c.closed && !c.answered && now > c.deadline_ms) {
            respond(c, 400, "text/plain; charset=utf-8", "request not complete in time\n", false);
        }
    }
    if ((fds[0].revents & POLLIN) != 0) {
        accept_all();
    }
    for (Connection& c : connections_) {
        if (c.closed) {
            ::close(c.fd);
        }
    }
    connections_.erase(std::remove_if(connections_.begin(), connections_.end(),
                                      [](const Connection& c) { return c.closed; }),
                       connections_.end());
}

void Server::accept_all() {
    while (connections_.size() < kMaxConnections) {
        const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) {
            return; // EAGAIN: no more waiting, or a transient error the next poll retries
        }
        Connection c;
        c.fd = fd;
        c.id = next_id_++;
        c.deadline_ms = now_ms() + kRequestTimeoutMs;
        connections_.push_back(std::move(c));
    }
}

void Server::read_from(Connection& c) {
    char buf[4096];
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
        c.closed = true; // the client went away
        return;
    }
    if (n < 0 || c.answered) {
        return; // nothing now, or bytes after the request: ignored
    }
    c.in.append(buf, static_cast<std::size_t>(n));
    const std::size_t end = head_end(c.in);
    if (end == std::string::npos) {
        if (c.in.size() > kMaxRequestHead) {
            respond(c, 431, "text/plain; charset=utf-8", "request head too long\n", false);
        }
        return;
    }
    c.in.resize(std::min(end, c.in.size()));
    answer(c);
}

void Server::answer(Connection& c) {
    const std::optional<Request> request = parse_request(c.in);
    c.in.clear();
    if (!request) {
        respond(c, 400, "text/plain; charset=utf-8", "not an HTTP/1.x request line\n", false);
        return;
    }
    const Route r = route(*request);
    if (r.status != 200) {
        respond(c, r.status, "text/plain; charset=utf-8", r.problem + "\n", r.head);
        return;
    }
    if (r.events) {
        if (!events_enabled_) {
            respond(c, 404, "text/plain; charset=utf-8",
                    "no stream: imu-sim view was started "
                    "without a PORT or CAPTURE\n",
                    r.head);
            return;
        }
        c.answered = true;
        c.events = true;
        c.out += "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\n"
                 "Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n\r\n";
        if (on_subscribe) {
            on_subscribe(c.id);
        }
        return;
    }
    const std::optional<std::string_view> body = files_ ? files_(r.file) : std::nullopt;
    if (!body) {
        respond(c, 404, "text/plain; charset=utf-8", "no such file: " + r.file + "\n", r.head);
        return;
    }
    respond(c, 200, content_type(r.file), *body, r.head);
}

void Server::respond(Connection& c, int status, std::string_view type, std::string_view body,
                     bool head) {
    c.answered = true;
    c.out += "HTTP/1.1 " + std::to_string(status) + " " + reason(status) +
             "\r\nContent-Type: " + std::string(type) +
             "\r\nContent-Length: " + std::to_string(body.size()) +
             "\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff"
             "\r\nConnection: close\r\n\r\n";
    if (!head) {
        c.out += body;
    }
}

void Server::write_to(Connection& c) {
    while (c.sent < c.out.size()) {
        const ssize_t n = ::send(c.fd, c.out.data() + c.sent, c.out.size() - c.sent, MSG_NOSIGNAL);
        if (n < 0) {
            if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
                c.closed = true;
            }
            return;
        }
        c.sent += static_cast<std::size_t>(n);
    }
    c.out.clear();
    c.sent = 0;
    if (c.answered && !c.events) {
        c.closed = true; // the response is complete
    }
}

Server::Connection* Server::find(ClientId id) {
    for (Connection& c : connections_) {
        if (c.id == id && !c.closed) {
            return &c;
        }
    }
    return nullptr;
}

const Server::Connection* Server::find(ClientId id) const {
    for (const Connection& c : connections_) {
        if (c.id == id && !c.closed) {
            return &c;
        }
    }
    return nullptr;
}

bool Server::send_event(ClientId id, std::string_view name, std::string_view data) {
    Connection* c = find(id);
    if (c == nullptr || !c->events) {
        return false;
    }
    const std::string event = format_event(name, data);
    if (c->out.size() - c->sent + event.size() > kMaxBacklog) {
        return false;
    }
    c->out += event;
    return true;
}

void Server::broadcast(std::string_view name, std::string_view data) {
    const std::string event = format_event(name, data);
    for (Connection& c : connections_) {
        if (!c.events || c.closed) {
            continue;
        }
        if (c.out.size() - c.sent + event.size() > kMaxBacklog) {
            c.closed = true; // too far behind: it reconnects and starts from now
            continue;
        }
        c.out += event;
    }
}

std::optional<std::size_t> Server::backlog(ClientId id) const {
    const Connection* c = find(id);
    if (c == nullptr) {
        return std::nullopt;
    }
    return c->out.size() - c->sent;
}

std::vector<Server::ClientId> Server::subscribers() const {
    std::vector<ClientId> ids;
    for (const Connection& c : connections_) {
        if (c.events && !c.closed) {
            ids.push_back(c.id);
        }
    }
    return ids;
}

} // namespace imu_sim::http
