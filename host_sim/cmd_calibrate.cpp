// imu-sim calibrate: the accelerometer offsets, scales and cross-axis terms and the gyro bias
// from a capture held still in several orientations (host_sim/lib/calibration_solve.hpp),
// printed with the residual of every pose, and written as CAL.json for `replay --calibration`.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/lib/calibration_file.hpp"
#include "host_sim/lib/calibration_solve.hpp"
#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/file_io.hpp"
#include "host_sim/lib/replay_input.hpp"
#include "host_sim/lib/sample_csv.hpp"

namespace {

namespace cal = imu_sim::calibration;

void print_poses(const cal::Capture& capture, const std::vector<cal::Pose>& poses,
                 const cal::Solution& solution) {
    std::printf("pose  t_s              face  samples  accel_g                       "
                "residual_mg\n");
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const cal::Pose& p = poses[k];
        const double t0 = static_cast<double>(p.first) / capture.sample_rate_hz;
        const double t1 = static_cast<double>(p.first + p.count) / capture.sample_rate_hz;
        char range[32];
        std::snprintf(range, sizeof range, "%.2f-%.2f", t0, t1);
        char residual[32] = "-";
        if (solution.ok) {
            std::snprintf(residual, sizeof residual, "%+.2f", solution.residual_mg[k]);
        }
        std::printf("%4zu  %-15s  %-4s  %7zu  %+.4f %+.4f %+.4f  %s\n", k + 1, range,
                    p.face >= 0 ? cal::kFaceNames[p.face] : "-", p.count, p.accel_g[0],
                    p.accel_g[1], p.accel_g[2], residual);
    }
}

void print_solution(const cal::Solution& s, cal::Method method) {
    std::printf("method %s\n", cal::method_name(method));
    std::printf("accel offset g      %+.5f %+.5f %+.5f\n", s.offset_g[0], s.offset_g[1],
                s.offset_g[2]);
    const cal::Vec scale = s.scale();
    std::printf("accel scale         %.5f %.5f %.5f\n", scale[0], scale[1], scale[2]);
    std::printf("accel cross-axis    xy %+.5f xz %+.5f yx %+.5f yz %+.5f zx %+.5f zy %+.5f\n",
                s.sensitivity[0][1], s.sensitivity[0][2], s.sensitivity[1][0], s.sensitivity[1][2],
                s.sensitivity[2][0], s.sensitivity[2][1]);
}

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser(
        "calibrate", "calibrate CAPTURE [--method six|fit|board] [-o CAL.json] [--commands FILE]",
        {{"method", '\0', "M",
          "six (default): each face up and down; fit: least squares over any still poses; "
          "board: what the board's cal six and cal compute"},
         {"output", 'o', "FILE", "write the calibration (JSON) for replay --calibration"},
         {"commands", '\0', "FILE",
          "write the board commands that set it (cal ao0 .. cal gg22, Q7.24), one per line"}},
        "Finds the still poses (held at least 1 s) in a sample CSV or register trace and\n"
        "computes the accelerometer offset, scale and cross-axis terms and the gyro bias\n"
        "(docs/calibration.md). Exit status 1 when poses are missing or no solution exists.");
    int exit_code = 0;
    const auto parsed = parser.parse_or_exit(args, exit_code);
    if (!parsed) {
        return exit_code;
    }
    if (parsed->positionals().size() != 1) {
        return parser.usage_error("expected one CAPTURE (sample CSV or trace)");
    }
    std::string error;
    std::string choice = "six";
    if (!imu_sim::cli::get_choice(*parsed, "method", choice, {"six", "fit", "board"}, error)) {
        return parser.usage_error(error);
    }
    const cal::Method method = choice == "fit"     ? cal::Method::Fit
                               : choice == "board" ? cal::Method::Board
                                                   : cal::Method::SixPosition;
    const std::string& in = parsed->positionals()[0];
    const auto output = parsed->get("output");
    const auto commands = parsed->get("commands");
    std::vector<std::string> outputs;
    for (const auto& o : {output, commands}) {
        if (o) {
            outputs.push_back(*o);
        }
    }
    if (!imu_sim::io::check_distinct({in}, outputs, error)) {
        return parser.failure(error);
    }
    const auto loaded = imu_sim::load_replay_input(in);
    if (!loaded.trace) {
        return parser.failure(loaded.error);
    }
    std::optional<cal::Capture> capture;
    if (loaded.from_csv) {
        // The sample CSV itself: every row, at its own ranges (no import round trip).
        const auto file = imu_sim::load_sample_csv(in);
        if (!file.file) {
            return parser.failure(file.error);
        }
        capture = cal::capture_from_samples(*file.file);
    } else {
        capture = cal::capture_from_trace(*loaded.trace, in, error);
        if (!capture) {
            return parser.failure(error);
        }
    }
    const std::vector<cal::Pose> poses = cal::detect_poses(*capture);
    cal::Solution solution = method == cal::Method::Board ? cal::solve_board(*capture, poses)
                                                          : cal::solve(poses, method);
    if (method != cal::Method::Board) {
        cal::solve_gyro_gain(*capture, poses, solution);
    }
    std::printf("%s: %zu samples at %g Hz, %zu still poses\n", in.c_str(), capture->readings.size(),
                capture->sample_rate_hz, poses.size());
    if (poses.empty()) {
        return parser.failure(in + ": " + solution.error);
    }
    print_poses(*capture, poses, solution);
    if (solution.ok) {
        print_solution(solution, method);
    }
    std::printf("gyro offset dps     %+.4f %+.4f %+.4f\n", solution.gyro_bias_dps[0],
                solution.gyro_bias_dps[1], solution.gyro_bias_dps[2]);
    if (!solution.ok) {
        return parser.failure(in + ": " + solution.error);
    }
    if (solution.gyro_gain_fitted) {
        double worst = 0.0;
        for (const double r : solution.move_residual_deg) {
            worst = std::max(worst, r);
        }
        const cal::Mat& g = solution.gyro_sensitivity;
        std::printf("gyro scale          %.5f %.5f %.5f\n", g[0][0], g[1][1], g[2][2]);
        std::printf("gyro cross-axis     xy %+.5f xz %+.5f yx %+.5f yz %+.5f zx %+.5f zy %+.5f\n",
                    g[0][1], g[0][2], g[1][0], g[1][2], g[2][0], g[2][1]);
        std::printf("gyro moves          %zu, residual at most %.3f deg\n",
                    solution.move_residual_deg.size(), worst);
    } else {
        std::printf("%s\n", solution.gyro_note.c_str());
    }
    if (output && !imu_sim::io::write_file(*output, cal::to_json(solution, method), error)) {
        return parser.failure(error);
    }
    if (commands &&
        !imu_sim::io::write_file(*commands, cal::board_commands(solution.to_board()), error)) {
        return parser.failure(error);
    }
    return 0;
}

const bool registered = imu_sim::register_command(
    {"calibrate",
     "accel and gyro offsets, scales and cross-axis terms from still poses -> CAL.json", &run});

} // namespace
