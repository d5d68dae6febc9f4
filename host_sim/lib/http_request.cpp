#include "host_sim/lib/http_request.hpp"

#include <array>
#include <utility>

namespace imu_sim::http {

namespace {

int hex_value(char c) {
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

/// %XX-decodes `in`; false on a truncated or non-hex escape.
bool percent_decode(std::string_view in, std::string& out) {
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (in[i] != '%') {
            out += in[i];
            continue;
        }
        if (i + 2 >= in.size()) {
            return false;
        }
        const int hi = hex_value(in[i + 1]);
        const int lo = hex_value(in[i + 2]);
        if (hi < 0 || lo < 0) {
            return false;
        }
        out += static_cast<char>(hi * 16 + lo);
        i += 2;
    }
    return true;
}

Route refuse(int status, std::string problem) {
    Route r;
    r.status = status;
    r.problem = std::move(problem);
    return r;
}

} // namespace

std::optional<Request> parse_request(std::string_view head) {
    const std::size_t eol = head.find('\n');
    std::string_view line = head.substr(0, eol);
    if (!line.empty() && line.back() == '\r') {
        line.remove_suffix(1);
    }
    const std::size_t sp1 = line.find(' ');
    if (sp1 == std::string_view::npos || sp1 == 0) {
        return std::nullopt;
    }
    const std::size_t sp2 = line.find(' ', sp1 + 1);
    if (sp2 == std::string_view::npos || sp2 == sp1 + 1) {
        return std::nullopt;
    }
    const std::string_view version = line.substr(sp2 + 1);
    if (version != "HTTP/1.0" && version != "HTTP/1.1") {
        return std::nullopt;
    }
    return Request{std::string(line.substr(0, sp1)),
                   std::string(line.substr(sp1 + 1, sp2 - sp1 - 1))};
}

Route route(const Request& request) {
    if (request.method != "GET" && request.method != "HEAD") {
        return refuse(405, "only GET and HEAD are served");
    }
    std::string_view target = request.target;
    target = target.substr(0, target.find_first_of("?#"));
    if (target.empty() || target[0] != '/') {
        return refuse(400, "the request target is not a path");
    }
    std::string path;
    if (!percent_decode(target, path)) {
        return refuse(400, "a bad %-escape in the path");
    }
    // Segment by segment: nothing may climb out of the page or name a hidden file.
    std::size_t start = 1;
    while (start <= path.size() && path != "/") {
        const std::size_t slash = path.find('/', start);
        const std::string_view segment = std::string_view(path).substr(
            start, slash == std::string::npos ? std::string::npos : slash - start);
        if (segment.empty() || segment[0] == '.') {
            return refuse(400, "a path segment that is empty or starts with '.'");
        }
        if (slash == std::string::npos) {
            break;
        }
        start = slash + 1;
    }
    if (path.find('\0') != std::string::npos || path.find('\\') != std::string::npos) {
        return refuse(400, "a NUL or backslash in the path");
    }
    Route r;
    r.status = 200;
    r.head = request.method == "HEAD";
    if (path == "/events") {
        r.events = true;
    } else {
        r.file = path == "/" ? "index.html" : path.substr(1);
    }
    return r;
}

const char* content_type(std::string_view file) {
    struct Type {
        std::string_view extension;
        const char* type;
    };
    static constexpr std::array<Type, 9> kTypes{{
        {".html", "text/html; charset=utf-8"},
        {".js", "text/javascript; charset=utf-8"},
        {".css", "text/css; charset=utf-8"},
        {".json", "application/json"},
        {".png", "image/png"},
        {".svg", "image/svg+xml"},
        {".ico", "image/x-icon"},
        {".txt", "text/plain; charset=utf-8"},
        {".LICENSE", "text/plain; charset=utf-8"},
    }};
    for (const Type& t : kTypes) {
        if (file.size() > t.extension.size() &&
            file.substr(file.size() - t.extension.size()) == t.extension) {
            return t.type;
        }
    }
    return "application/octet-stream";
}

const char* reason(int status) {
    switch (status) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 431: return "Request Header Fields Too Large";
    case 503: return "Service Unavailable";
    default: return "Error";
    }
}

} // namespace imu_sim::http
