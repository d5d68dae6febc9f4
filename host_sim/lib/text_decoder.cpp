#include "host_sim/lib/text_decoder.hpp"

#include "host_sim/lib/file_io.hpp"

#include <array>
#include <cmath>
#include <string_view>
#include <utility>

namespace imu_sim::decode {

namespace {

/// Splits on commas into at most N fields; false when there are more.
template <std::size_t N>
bool split_fields(std::string_view line, std::array<std::string_view, N>& fields,
                  std::size_t& count) {
    count = 0;
    std::size_t start = 0;
    while (true) {
        if (count == N) {
            return false;
        }
        const std::size_t comma = line.find(',', start);
        fields[count++] =
            line.substr(start, comma == std::string_view::npos ? comma : comma - start);
        if (comma == std::string_view::npos) {
            return true;
        }
        start = comma + 1;
    }
}

bool parse_u32(std::string_view s, std::uint32_t max, std::uint32_t& out) {
    if (s.empty() || s.size() > 10) {
        return false;
    }
    std::uint64_t v = 0;
    for (char c : s) {
        if (c < '0' || c > '9') {
            return false;
        }
        v = v * 10U + static_cast<std::uint64_t>(c - '0');
    }
    if (v > max) {
        return false;
    }
    out = static_cast<std::uint32_t>(v);
    return true;
}

/// "-?digits.digits" (at most 15 digits in all) -> value and number of decimals. The value is
/// m / 10^d with m and 10^d exact doubles, so the one correctly rounded division gives the same
/// double as strtod of the text.
bool parse_decimal(std::string_view s, double& value, std::size_t& decimals) {
    const bool negative = !s.empty() && s[0] == '-';
    std::size_t i = negative ? 1 : 0;
    std::uint64_t m = 0;
    std::size_t digits = 0;
    const std::size_t int_start = i;
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i, ++digits) {
        m = m * 10U + static_cast<std::uint64_t>(s[i] - '0');
    }
    if (i == int_start || i >= s.size() || s[i] != '.') {
        return false;
    }
    const std::size_t frac_start = ++i;
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i, ++digits) {
        m = m * 10U + static_cast<std::uint64_t>(s[i] - '0');
    }
    if (i != s.size() || i == frac_start || digits > 15) {
        return false;
    }
    decimals = i - frac_start;
    double scale = 1.0;
    for (std::size_t k = 0; k < decimals; ++k) {
        scale *= 10.0; // exact up to 10^15
    }
    value = static_cast<double>(m) / scale;
    value = negative ? -value : value;
    return true;
}

bool parse_angle(std::string_view s) {
    if (s == "nan") {
        return true;
    }
    double v = 0.0;
    std::size_t d = 0;
    if (parse_decimal(s, v, d)) {
        return true;
    }
    // Zero decimals: a plain integer with optional sign.
    std::uint32_t u = 0;
    return parse_u32(!s.empty() && s[0] == '-' ? s.substr(1) : s, 0xFFFFFFFFU, u);
}

} // namespace

TextLineDecoder::TextLineDecoder(DecodeSinks sinks) : sinks_{std::move(sinks)} {
    line_.reserve(kMaxTextLineBytes);
}

void TextLineDecoder::feed(const std::uint8_t* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i, ++offset_) {
        const char c = static_cast<char>(data[i]);
        if (c == '\n' || c == '\0') {
            // 0x00 never occurs in text but ends every binary frame: what comes before it is
            // used if whole, else garbage, and a switch from binary to text resyncs at once.
            line_done(c == '\0' || !synced_);
            synced_ = true;
            line_start_ = offset_ + 1U;
            continue;
        }
        if (line_bytes_ < kMaxTextLineBytes) {
            line_.push_back(c);
        }
        ++line_bytes_;
        cr_last_ = c == '\r';
    }
}

void TextLineDecoder::finish() {
    line_done(true);
    timeline_.finish(stats_);
}

const char* TextLineDecoder::parse(DecodedSample& out, std::uint32_t& time_us,
                                   std::size_t& decimals) const {
    for (char c : line_) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20U || u > 0x7EU) {
            return "control or non-ASCII byte in text line";
        }
    }
    std::array<std::string_view, 17> fields{};
    std::size_t count = 0;
    if (!split_fields(std::string_view(line_), fields, count) ||
        (count != 7 && count != 10 && count != 14 && count != 17)) {
        return "text line without 7, 10, 14 or 17 fields";
    }
    // 14 and 17: the sensor values after the flags (gyro rad/s, accel g, degC).
    const bool with_values = count >= 14;
    const std::size_t flags_at = with_values ? count - 8 : count - 1;
    if (!parse_u32(fields[0], 0xFFFFFFFFU, out.sequence)) {
        return "bad sequence number";
    }
    if (!parse_u32(fields[1], 0xFFFFFFFFU, time_us)) {
        return "bad time_us";
    }
    decimals = 0;
    for (std::size_t i = 0; i < 4; ++i) {
        std::size_t d = 0;
        if (!parse_decimal(fields[2 + i], out.q[i], d)) {
            return "bad quaternion component";
        }
        if (i > 0 && d != decimals) {
            return "quaternion components with different decimals (dropped digit?)";
        }
        decimals = d;
    }
    if (flags_at == 9) {
        for (std::size_t i = 6; i < 9; ++i) {
            if (!parse_angle(fields[i])) {
                return "bad Euler angle";
            }
        }
    }
    std::uint32_t flags = 0;
    if (!parse_u32(fields[flags_at], 255U, flags)) {
        return "bad flags";
    }
    out.flags = static_cast<std::uint8_t>(flags);
    if (with_values) {
        double v[7] = {};
        for (std::size_t i = 0; i < 7; ++i) {
            std::size_t d = 0;
            if (!parse_decimal(fields[flags_at + 1 + i], v[i], d)) {
                return "bad sensor value";
            }
        }
        out.values = SampleValues{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6]};
    }
    return nullptr;
}

void TextLineDecoder::line_done(bool lenient) {
    if (cr_last_) { // CRLF: the CR is part of the terminator
        if (line_bytes_ <= kMaxTextLineBytes) {
            line_.pop_back();
        }
        --line_bytes_;
        cr_last_ = false;
    }
    const std::size_t bytes = line_bytes_;
    const char* problem = nullptr;
    DecodedSample s{};
    std::uint32_t time_us = 0;
    if (bytes == 0U) {
        // empty line: nothing
    } else if (bytes > kMaxTextLineBytes) {
        problem = "text line too long";
    } else if (line_[0] == '#') {
        ++stats_.messages;
        if (sinks_.message) {
            const std::size_t skip = line_.size() > 1 && line_[1] == ' ' ? 2 : 1;
            sinks_.message(io::printable(line_.substr(skip)));
        }
    } else {
        std::size_t decimals = 0;
        problem = parse(s, time_us, decimals);
        if (problem == nullptr) {
            // Each component is within half a unit of its last decimal: |q| within 10^-d of 1.
            double tolerance = 1.0;
            for (std::size_t k = 0; k < decimals; ++k) {
                tolerance /= 10.0;
            }
            tolerance += 1e-6;
            const bool in_range = std::fabs(s.q[0]) <= 1.0 && std::fabs(s.q[1]) <= 1.0 &&
                                  std::fabs(s.q[2]) <= 1.0 && std::fabs(s.q[3]) <= 1.0;
            if (const char* why = check_unit_quaternion(s, in_range, tolerance)) {
                ++stats_.invalid;
                stats_.note_problem(line_start_, why);
            } else {
                timeline_.add(s, time_us, line_start_, stats_, sinks_.sample);
            }
        }
    }
    if (problem != nullptr) {
        stats_.garbage_bytes += bytes;
        if (!lenient) {
            ++stats_.malformed;
            stats_.note_problem(line_start_, problem);
        }
    }
    line_.clear();
    line_bytes_ = 0;
}

} // namespace imu_sim::decode
