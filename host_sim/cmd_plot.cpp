// imu-sim plot: an estimate's orientation over time as one SVG, against the truth when there is
// one: roll, pitch and yaw (unwrapped, so an angle through +-180 deg stays one line) or the
// quaternion's components, each estimate drawn over its truth; then, with a truth, the
// inclination error and the heading drift in panels of their own, with RMSE and max in their
// titles over the scored rows shown. Yaw (heading) is not observable without a magnetometer: the
// estimate is turned about the earth's vertical so its heading matches the truth's at the first
// scored row, which is the constant offset the inclination metric ignores anyway.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "fusion/euler.hpp"
#include "fusion/scalar.hpp"
#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/estimate_csv.hpp"
#include "host_sim/lib/eval.hpp"
#include "host_sim/lib/file_io.hpp"
#include "host_sim/lib/svg_plot.hpp"
#include "host_sim/lib/truth.hpp"

namespace {
using Q = fusion::Quaternion<double>;
constexpr double kDeg = 180.0 / fusion::pi_v<double>;
const char* const kTruthColour = "#9a9a9a";
const char* const kEstimateColour = "#d62728";

bool finite(const Q& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

/// `v` moved by whole turns to be nearest `near` (an unwrapped angle stays continuous).
double nearest_turn(double v, double near) {
    return v - 360.0 * std::round((v - near) / 360.0);
}

/// Adds a point, or a gap (nan) that breaks the line.
void add(imu_sim::svg::Series& s, double t, double v) {
    s.t.push_back(t);
    s.y.push_back(v);
}

/// Running RMSE and max of an error series.
struct ErrorStats {
    double sum_sq = 0.0;
    double max = 0.0;
    std::size_t n = 0;
    void add(double e) {
        if (std::isfinite(e)) {
            sum_sq += e * e;
            max = std::max(max, std::abs(e));
            ++n;
        }
    }
    [[nodiscard]] std::string text(const char* what) const {
        if (n == 0) {
            return std::string(what) + " (no scored rows shown)";
        }
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s: RMSE %.4f deg, max %.4f deg (%zu scored rows)", what,
                      std::sqrt(sum_sq / static_cast<double>(n)), max, n);
        return buf;
    }
};

/// The angle or component panels: truth (if any) and estimate, one Series each per panel.
struct OrientationPanels {
    explicit OrientationPanels(bool quat, bool with_truth) : quat_{quat} {
        const char* angle_names[3] = {"roll (x, unwrapped)", "pitch (y)",
                                      "yaw (z, unwrapped; heading aligned at the start)"};
        const char* quat_names[4] = {"qw", "qx", "qy", "qz"};
        const std::size_t n = quat ? 4 : 3;
        for (std::size_t k = 0; k < n; ++k) {
            imu_sim::svg::Panel p{quat ? quat_names[k] : angle_names[k], quat ? "" : "deg", {}};
            if (with_truth) {
                p.series.push_back({"truth", kTruthColour, {}, {}});
            }
            p.series.push_back({"estimate", kEstimateColour, {}, {}});
            panels.push_back(p);
        }
    }
    /// Values of one orientation, continuous with `last` (unwrapped angles, or the quaternion's
    /// sign nearest the last one), near `guide` when given (the truth's, so that the estimate
    /// and the truth share their turn or sign).
    std::vector<double> values(const Q& q, std::vector<double>& last,
                               const std::vector<double>* guide) const {
        std::vector<double> v;
        if (quat_) {
            v = {q.w, q.x, q.y, q.z};
            const std::vector<double>& ref = guide != nullptr ? *guide : last;
            if (!ref.empty()) {
                double dot = 0.0;
                for (std::size_t i = 0; i < 4; ++i) {
                    dot += v[i] * ref[i];
                }
                if (dot < 0.0) {
                    for (double& c : v) {
                        c = -c;
                    }
                }
            }
        } else {
            // Intrinsic ZYX: yaw, pitch, roll (the aerospace sequence).
            const auto a = fusion::to_euler(fusion::EulerSequence::ZYX,
                                            fusion::EulerConvention::Intrinsic, q.normalized())
                               .angles;
            v = {a.third * kDeg, a.second * kDeg, a.first * kDeg};
            const std::vector<double>& ref = guide != nullptr ? *guide : last;
            if (!ref.empty()) {
                v[0] = nearest_turn(v[0], ref[0]);
                v[2] = nearest_turn(v[2], ref[2]);
            }
        }
        last = v;
        return v;
    }
    void add_row(std::size_t series, double t, const std::vector<double>& v) {
        for (std::size_t k = 0; k < panels.size(); ++k) {
            add(panels[k].series[series], t, v.empty() ? std::nan("") : v[k]);
        }
    }

    std::vector<imu_sim::svg::Panel> panels;

  private:
    bool quat_;
};

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser(
        "plot", "plot ESTIMATE [--truth TRUTH] -o PLOT.svg [--quat] [--from S] [--to S]",
        {{"truth", '\0', "FILE", "sample CSV (tests/data/broad format) or orientation CSV"},
         {"output", 'o', "FILE", "the SVG to write; '-' = stdout"},
         {"quat", '\0', "", "the quaternion's components instead of roll, pitch and yaw"},
         {"from", '\0', "S", "first second shown (default: the start)"},
         {"to", '\0', "S", "last second shown (default: the end)"},
         {"title", '\0', "TEXT", "chart title (default: the file names)"}},
        "ESTIMATE's roll, pitch and yaw (or quaternion) over time, over TRUTH's when given; with\n"
        "a truth also the inclination error and the heading drift (as eval defines them), each\n"
        "in its own panel with its RMSE and max over the scored rows shown.");
    int exit_code = 0;
    const auto parsed = parser.parse_or_exit(args, exit_code);
    if (!parsed) {
        return exit_code;
    }
    const auto truth_path = parsed->get("truth");
    const auto output = parsed->get("output");
    if (!output || parsed->positionals().size() != 1) {
        return parser.usage_error("expected one ESTIMATE and -o PLOT.svg");
    }
    std::string error;
    double from = -1e300;
    double to = 1e300;
    if (!imu_sim::cli::get_number(*parsed, "from", from, error, -1e12, 1e12) ||
        !imu_sim::cli::get_number(*parsed, "to", to, error, -1e12, 1e12)) {
        return parser.usage_error(error);
    }
    if (!(from < to)) {
        return parser.usage_error("--from must be before --to");
    }
    const std::string& estimate_path = parsed->positionals()[0];
    std::vector<std::string> inputs{estimate_path};
    if (truth_path) {
        inputs.push_back(*truth_path);
    }
    if (!imu_sim::io::check_distinct(inputs, {*output}, error)) {
        return parser.failure(error);
    }
    imu_sim::EstimateFile estimate_file;
    if (!imu_sim::read_estimate_csv(estimate_path, estimate_file, error)) {
        return parser.failure(error);
    }
    const std::vector<imu_sim::EstimateRow>& estimate = estimate_file.rows;
    imu_sim::SampleFile truth;
    std::vector<std::size_t> truth_of;
    if (truth_path && !imu_sim::load_truth(*truth_path, truth, error)) {
        return parser.failure(error);
    }
    if (truth_path && !imu_sim::match_by_time(truth, estimate, truth_of, error)) {
        return parser.failure(estimate_path + " against " + *truth_path + ": " + error);
    }
    const auto reference = [&](std::size_t i) -> std::optional<Q> {
        if (!truth_path) {
            return std::nullopt;
        }
        const auto& r = truth.rows[truth_of[i]];
        const Q q{r.qw, r.qx, r.qy, r.qz};
        return finite(q) ? std::optional<Q>(q) : std::nullopt;
    };
    const auto scored = [&](std::size_t i) {
        return truth_path && truth.rows[truth_of[i]].moving && reference(i).has_value();
    };

    // Heading alignment at the first row where both are valid (and scored, if any is).
    Q align = Q::identity();
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        if (scored(i)) {
            const Q est{estimate[i].qw, estimate[i].qx, estimate[i].qy, estimate[i].qz};
            const Q d = reference(i)->normalized() * est.normalized().conjugate();
            const double psi = 2.0 * std::atan2(d.z, d.w);
            align = Q{std::cos(psi / 2), 0.0, 0.0, std::sin(psi / 2)};
            break;
        }
    }

    const bool quat = parsed->has("quat");
    OrientationPanels orientation(quat, truth_path.has_value());
    imu_sim::svg::Panel incl{"", "deg", {{"inclination error", "#1f77b4", {}, {}}}};
    imu_sim::svg::Panel heading{"", "deg", {{"heading drift", "#ff7f0e", {}, {}}}};
    ErrorStats incl_stats;
    // Heading drift as eval reports it: the heading error's change since the first scored row,
    // here unwrapped so that it stays one line; its value at the last scored row and its max.
    std::optional<double> first_heading;
    double drift = 0.0;
    double last_drift = std::nan("");
    double max_drift = 0.0;
    std::vector<double> last_truth;
    std::vector<double> last_estimate;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        const double t = estimate[i].t_s;
        if (t < from || t > to) {
            continue;
        }
        ++shown;
        const std::optional<Q> ref = reference(i);
        const std::size_t est_series = truth_path ? 1 : 0;
        if (truth_path) {
            orientation.add_row(
                0, t, ref ? orientation.values(*ref, last_truth, nullptr) : std::vector<double>{});
        }
        const Q est = align * Q{estimate[i].qw, estimate[i].qx, estimate[i].qy, estimate[i].qz};
        orientation.add_row(est_series, t,
                            orientation.values(est, last_estimate,
                                               ref && !last_truth.empty() ? &last_truth : nullptr));
        if (truth_path) {
            // The errors of the estimate as eval scores it: before the heading alignment.
            const double e[4] = {estimate[i].qw, estimate[i].qx, estimate[i].qy, estimate[i].qz};
            const double nan = std::nan("");
            double ie = nan;
            double he = nan;
            if (ref) {
                const double q[4] = {ref->w, ref->x, ref->y, ref->z};
                ie = imu_sim::inclination_error_deg(e, q);
                he = imu_sim::heading_error_deg(e, q);
            }
            add(incl.series[0], t, ie);
            if (scored(i) && std::isfinite(he)) {
                if (!first_heading) {
                    first_heading = he;
                }
                drift = nearest_turn(he - *first_heading, drift);
                last_drift = drift;
                max_drift = std::max(max_drift, std::abs(drift));
            }
            add(heading.series[0], t, first_heading && std::isfinite(he) ? drift : std::nan(""));
            if (scored(i)) {
                incl_stats.add(ie);
            }
        }
    }
    if (shown == 0) {
        return parser.failure(estimate_path + ": no rows between --from and --to");
    }
    std::vector<imu_sim::svg::Panel> panels = orientation.panels;
    if (truth_path) {
        incl.title = incl_stats.text("inclination error");
        char text[200];
        std::snprintf(text, sizeof text,
                      "heading drift since the first scored row: %.3f deg at the last, max %.3f "
                      "deg (not observable without a magnetometer)",
                      last_drift, max_drift);
        heading.title = text;
        panels.push_back(incl);
        panels.push_back(heading);
    }
    const std::string title = parsed->get("title").value_or(
        truth_path ? estimate_path + " against " + *truth_path : estimate_path);
    const std::string svg = imu_sim::svg::render(title, panels);
    if (!imu_sim::io::write_file(*output, svg, error)) {
        return parser.failure(error);
    }
    std::fprintf(stderr, "imu-sim plot: wrote %s (%zu samples)\n", output->c_str(), shown);
    if (truth_path) {
        std::fprintf(stderr, "imu-sim plot: %s\n", incl_stats.text("inclination error").c_str());
    }
    return 0;
}

const bool registered = imu_sim::register_command(
    {"plot", "SVG of an estimate's orientation over time, against a truth and its errors", &run});

} // namespace
