#pragma once
// The pure part of `imu-sim view`'s HTTP server (http_server.hpp): parsing a request head,
// mapping its target to a file name of the page, and the content type of a file name. No
// sockets here, so every rule is unit-tested (tests/host_sim/test_http.cpp).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace imu_sim::http {

/// Longest request head accepted (request line and headers up to the blank line).
inline constexpr std::size_t kMaxRequestHead = 8192;

struct Request {
    std::string method; ///< e.g. "GET"
    std::string target; ///< as sent, e.g. "/vendor/three.module.min.js?v=1"
};

/// What answering a request needs: a status, and for 200 a file name or the event stream.
struct Route {
    int status = 404;    ///< 200, 400, 404, 405
    std::string file;    ///< with status 200 and !events: the page file, e.g. "index.html"
    bool events = false; ///< GET /events: the server-sent event stream
    bool head = false;   ///< HEAD: headers only
    std::string problem; ///< for an error status: one line for the response body
};

/// Parses `head` (everything before the blank line, CRLF or LF line ends). nullopt when the
/// request line is not `METHOD TARGET HTTP/1.x`.
std::optional<Request> parse_request(std::string_view head);

/// Maps a request to a route. GET and HEAD only (else 405). The target must be an origin-form
/// path: the query and fragment are ignored, %XX escapes decoded; a path with a NUL, a
/// backslash, or a segment that is empty or starts with '.' (so "..", whatever its encoding)
/// is refused with 400 before any lookup. "/" is "index.html", "/events" the event stream.
Route route(const Request& request);

/// The Content-Type for a file name by its extension; "application/octet-stream" otherwise.
const char* content_type(std::string_view file);

/// The reason phrase of the statuses the server sends.
const char* reason(int status);

} // namespace imu_sim::http
