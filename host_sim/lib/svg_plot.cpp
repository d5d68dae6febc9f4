#include "host_sim/lib/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace imu_sim::svg {
namespace {
constexpr int kLeft = 70;
constexpr int kRight = 20;
constexpr int kTop = 40;
constexpr int kGap = 40;

std::string num(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return text;
}

std::string label(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
    return text;
}

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `count` ticks over span.
double tick_step(double span, int count) {
    const double raw = span / count;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (raw <= m * p) {
            return m * p;
        }
    }
    return 10 * p;
}

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    [[nodiscard]] bool valid() const { return lo <= hi; }
};

/// Polyline points of one series, reduced to min/max per pixel column.
std::vector<std::string> polylines(const Series& s, double t0, double t1, double y0, double y1,
                                   int x, int y, int w, int h) {
    std::vector<std::string> lines;
    std::string current;
    const auto px = [&](double t) { return x + (t - t0) / (t1 - t0) * w; };
    const auto py = [&](double v) { return y + h - (v - y0) / (y1 - y0) * h; };
    int column = -1;
    double cmin = 0;
    double cmax = 0;
    double first = 0;
    double last = 0;
    bool open = false;
    const auto flush = [&]() {
        if (column < 0) {
            return;
        }
        const double cx = x + column + 0.5;
        // first, extremes, last: keeps the shape inside the column and the joins between them.
        for (double v : {first, cmin, cmax, last}) {
            current += num(cx) + "," + num(py(v)) + " ";
        }
        column = -1;
    };
    for (std::size_t i = 0; i < s.t.size() && i < s.y.size(); ++i) {
        const double v = s.y[i];
        if (!std::isfinite(v) || !std::isfinite(s.t[i])) {
            flush();
            if (!current.empty()) {
                lines.push_back(current);
                current.clear();
            }
            open = false;
            continue;
        }
        const int c = static_cast<int>(std::floor(px(s.t[i]) - x));
        if (c != column) {
            flush();
            column = c;
            cmin = cmax = first = v;
        }
        cmin = std::min(cmin, v);
        cmax = std::max(cmax, v);
        last = v;
        open = true;
    }
    flush();
    if (open && !current.empty()) {
        lines.push_back(current);
    }
    return lines;
}
} // namespace

std::string render(const std::string& title, const std::vector<Panel>& panels, int width,
                   int panel_height) {
    Range time;
    for (const auto& p : panels) {
        for (const auto& s : p.series) {
            for (double t : s.t) {
                time.add(t);
            }
        }
    }
    if (!time.valid() || !(time.hi > time.lo)) {
        time.lo = 0;
        time.hi = 1;
    }
    const int plot_w = width - kLeft - kRight;
    const int plot_h = panel_height - kGap;
    const int height = kTop + static_cast<int>(panels.size()) * panel_height + 30;

    std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
                      "\" height=\"" + std::to_string(height) +
                      "\" font-family=\"sans-serif\" font-size=\"12\">\n"
                      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
                      "<text x=\"" +
                      std::to_string(width / 2) +
                      "\" y=\"22\" text-anchor=\"middle\" font-size=\"16\">" + escape(title) +
                      "</text>\n";
    for (std::size_t k = 0; k < panels.size(); ++k) {
        const Panel& p = panels[k];
        const int y = kTop + static_cast<int>(k) * panel_height + 16;
        Range r;
        for (const auto& s : p.series) {
            for (double v : s.y) {
                r.add(v);
            }
        }
        if (!r.valid()) {
            r.lo = -1;
            r.hi = 1;
        }
        if (!(r.hi - r.lo > 1e-9)) {
            r.lo -= 1;
            r.hi += 1;
        }
        const double ystep = tick_step(r.hi - r.lo, 5);
        const double y0 = std::floor(r.lo / ystep) * ystep;
        const double y1 = std::ceil(r.hi / ystep) * ystep;
        svg += "<text x=\"" + std::to_string(kLeft) + "\" y=\"" + std::to_string(y - 4) +
               "\" font-weight=\"bold\">" + escape(p.title) + "</text>\n";
        svg += "<rect x=\"" + std::to_string(kLeft) + "\" y=\"" + std::to_string(y) +
               "\" width=\"" + std::to_string(plot_w) + "\" height=\"" + std::to_string(plot_h) +
               "\" fill=\"none\" stroke=\"#444\"/>\n";
        // Tick positions: accumulated rounding moves a tick by ulps, and the half-step margin of
        // the bound keeps the last tick. NOLINTNEXTLINE(clang-analyzer-security.FloatLoopCounter)
        for (double v = y0; v <= y1 + ystep / 2; v += ystep) {
            const double yy = y + plot_h - (v - y0) / (y1 - y0) * plot_h;
            svg += "<line x1=\"" + std::to_string(kLeft) + "\" x2=\"" +
                   std::to_string(kLeft + plot_w) + "\" y1=\"" + num(yy) + "\" y2=\"" + num(yy) +
                   "\" stroke=\"#ddd\"/>\n<text x=\"" + std::to_string(kLeft - 6) + "\" y=\"" +
                   num(yy + 4) + "\" text-anchor=\"end\">" + label(v) + "</text>\n";
        }
        const double tstep = tick_step(time.hi - time.lo, 10);
        // Time ticks, as above. NOLINTNEXTLINE(clang-analyzer-security.FloatLoopCounter)
        for (double t = std::ceil(time.lo / tstep) * tstep; t <= time.hi; t += tstep) {
            const double xx = kLeft + (t - time.lo) / (time.hi - time.lo) * plot_w;
            svg += "<line x1=\"" + num(xx) + "\" x2=\"" + num(xx) + "\" y1=\"" + std::to_string(y) +
                   "\" y2=\"" + std::to_string(y + plot_h) + "\" stroke=\"#eee\"/>\n";
            if (k + 1 == panels.size()) {
                svg += "<text x=\"" + num(xx) + "\" y=\"" + std::to_string(y + plot_h + 16) +
                       "\" text-anchor=\"middle\">" + label(t) + "</text>\n";
            }
        }
        svg += "<text transform=\"translate(16," + std::to_string(y + plot_h / 2) +
               ") rotate(-90)\" text-anchor=\"middle\">" + escape(p.y_label) + "</text>\n";
        int legend_x = kLeft + plot_w - 10;
        for (auto it = p.series.rbegin(); it != p.series.rend(); ++it) {
            legend_x -= 10 + 7 * static_cast<int>(it->label.size()) + 24;
            svg += "<line x1=\"" + std::to_string(legend_x) + "\" x2=\"" +
                   std::to_string(legend_x + 20) + "\" y1=\"" + std::to_string(y - 8) + "\" y2=\"" +
                   std::to_string(y - 8) + "\" stroke=\"" + it->colour +
                   "\" stroke-width=\"2\"/><text x=\"" + std::to_string(legend_x + 24) + "\" y=\"" +
                   std::to_string(y - 4) + "\">" + escape(it->label) + "</text>\n";
        }
        for (std::size_t j = 0; j < p.series.size(); ++j) {
            const auto& s = p.series[j];
            // Series drawn first are wider, so one drawn on top of it leaves it visible.
            const double stroke = j + 1 < p.series.size() ? 3.0 : 1.2;
            for (const auto& points :
                 polylines(s, time.lo, time.hi, y0, y1, kLeft, y, plot_w, plot_h)) {
                svg += "<polyline fill=\"none\" stroke=\"" + s.colour + "\" stroke-width=\"" +
                       num(stroke) + "\" points=\"" + points + "\"/>\n";
            }
        }
    }
    svg += "<text x=\"" + std::to_string(kLeft + plot_w / 2) + "\" y=\"" +
           std::to_string(height - 6) + "\" text-anchor=\"middle\">time [s]</text>\n</svg>\n";
    return svg;
}

} // namespace imu_sim::svg
