// imu-sim view's request rules (host_sim/lib/http_request.hpp): what is served, what is refused.
#include <gtest/gtest.h>

#include "host_sim/lib/http_request.hpp"

namespace {

using imu_sim::http::parse_request;
using imu_sim::http::Request;
using imu_sim::http::route;

imu_sim::http::Route get(const std::string& target) {
    return route(Request{"GET", target});
}

TEST(HttpRequest, ParsesTheRequestLine) {
    const auto r = parse_request("GET /viewer.js?x=1 HTTP/1.1\r\nHost: 127.0.0.1\r\n");
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->method, "GET");
    EXPECT_EQ(r->target, "/viewer.js?x=1");
}

TEST(HttpRequest, RefusesWhatIsNotARequestLine) {
    EXPECT_FALSE(parse_request("GET /\r\n").has_value());
    EXPECT_FALSE(parse_request("GET / HTTP/2\r\n").has_value());
    EXPECT_FALSE(parse_request(" / HTTP/1.1\r\n").has_value());
    EXPECT_FALSE(parse_request("").has_value());
}

TEST(HttpRoute, RootIsTheIndexAndEventsTheStream) {
    EXPECT_EQ(get("/").file, "index.html");
    EXPECT_EQ(get("/?reload").file, "index.html");
    EXPECT_TRUE(get("/events").events);
    EXPECT_EQ(get("/vendor/three.module.min.js").file, "vendor/three.module.min.js");
    EXPECT_EQ(get("/vendor%2Fthree.module.min.js").file, "vendor/three.module.min.js");
}

TEST(HttpRoute, RefusesPathsThatClimbOrHide) {
    for (const char* target :
         {"/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/vendor/..%2f..%2fREADME.md",
          "/.git/config", "/vendor//three.module.min.js", "/a%00b", "/a\\b", "/%zz", "/%4",
          "viewer.js", "http://example.com/"}) {
        EXPECT_EQ(get(target).status, 400) << target;
    }
}

TEST(HttpRoute, OnlyGetAndHead) {
    EXPECT_EQ(route(Request{"POST", "/"}).status, 405);
    EXPECT_EQ(route(Request{"DELETE", "/events"}).status, 405);
    const auto head = route(Request{"HEAD", "/"});
    EXPECT_EQ(head.status, 200);
    EXPECT_TRUE(head.head);
}

TEST(HttpContentType, ByExtension) {
    EXPECT_STREQ(imu_sim::http::content_type("index.html"), "text/html; charset=utf-8");
    EXPECT_STREQ(imu_sim::http::content_type("vendor/three.module.min.js"),
                 "text/javascript; charset=utf-8");
    EXPECT_STREQ(imu_sim::http::content_type("viewer.css"), "text/css; charset=utf-8");
    EXPECT_STREQ(imu_sim::http::content_type("vendor/three.LICENSE"), "text/plain; charset=utf-8");
    EXPECT_STREQ(imu_sim::http::content_type("js"), "application/octet-stream");
}

} // namespace
