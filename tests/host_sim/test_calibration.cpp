// imu-sim calibrate's solvers (host_sim/lib/calibration_solve.hpp) against the simulator's
// known accelerometer errors (gen --scenario six-position), the missing-pose report, bad input,
// the calibration file, and the gyro bias stated for the real MPU-6050 recording of
// tests/data/mpu6050_real.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "host_sim/lib/calibration_file.hpp"
#include "host_sim/lib/calibration_solve.hpp"
#include "host_sim/lib/generate.hpp"
#include "tests/host_sim/six_position_capture.hpp"

namespace {

namespace cal = imu_sim::calibration;

struct Simulated {
    cal::Capture capture;
    double offset_g[3];
    double matrix[3][3];
    double gyro_matrix[3][3];
    double mean_gyro_bias_dps[3];
};

/// A six-position capture of the realistic sensor of `sensor_seed` (motion seed `seed`).
Simulated six_position(std::uint64_t seed, std::uint64_t sensor_seed, double duration_s = 95.0) {
    const calibration_test::Generated g =
        calibration_test::generate_six_position(duration_s, seed, sensor_seed);
    Simulated out{};
    out.capture = cal::capture_from_samples(g.file);
    const auto b = g.model.accel_offset_g();
    out.offset_g[0] = b.x;
    out.offset_g[1] = b.y;
    out.offset_g[2] = b.z;
    for (int i = 0; i < 3; ++i) {
        out.mean_gyro_bias_dps[i] = g.mean_gyro_bias_dps[i];
        for (int j = 0; j < 3; ++j) {
            out.matrix[i][j] = g.model.accel_matrix()[i][j];
            out.gyro_matrix[i][j] = g.model.gyro_matrix()[i][j];
        }
    }
    return out;
}

void expect_matches_truth(const cal::Solution& s, const Simulated& truth, const char* what,
                          std::uint64_t seed) {
    ASSERT_TRUE(s.ok) << what << " seed " << seed << ": " << s.error;
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.offset_g[i], truth.offset_g[i], 2e-3)
            << what << " seed " << seed << " offset axis " << i;
        EXPECT_NEAR(s.sensitivity[i][i] / truth.matrix[i][i], 1.0, 2e-3)
            << what << " seed " << seed << " scale axis " << i;
    }
}

TEST(CalibrationSixPosition, FindsTheSimulatorsOffsetsScalesAndCrossAxisTerms) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const Simulated sim = six_position(seed, 100 + seed);
        const auto poses = cal::detect_poses(sim.capture);
        const cal::Solution s = cal::solve(poses, cal::Method::SixPosition);
        expect_matches_truth(s, sim, "six-position", seed);
        double worst_offset = 0.0;
        double worst_scale = 0.0;
        for (std::size_t i = 0; i < 3; ++i) {
            worst_offset = std::max(worst_offset, std::fabs(s.offset_g[i] - sim.offset_g[i]));
            worst_scale =
                std::max(worst_scale, std::fabs(s.sensitivity[i][i] / sim.matrix[i][i] - 1.0));
            for (std::size_t j = 0; j < 3; ++j) {
                // The six faces give the whole matrix: cross-axis terms to 0.05 %.
                EXPECT_NEAR(s.sensitivity[i][j], sim.matrix[i][j], 5e-4)
                    << "seed " << seed << " (" << i << ", " << j << ")";
            }
        }
        std::printf("six-position seed %llu: offset error %.3f mg, scale error %.4f %%\n",
                    static_cast<unsigned long long>(seed), worst_offset * 1e3, worst_scale * 1e2);
    }
}

TEST(CalibrationBoard, TheBoardsOwnComputationFindsTheSimulatorsOffsetsAndScales) {
    // --method board: the firmware's six-position session (integer, one-second windows, the
    // diagonal only) on the capture's register values.
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const Simulated sim = six_position(seed, 100 + seed);
        const auto poses = cal::detect_poses(sim.capture);
        const cal::Solution s = cal::solve_board(sim.capture, poses);
        expect_matches_truth(s, sim, "board", seed);
        double worst_offset = 0.0;
        double worst_scale = 0.0;
        double worst_gyro = 0.0;
        for (std::size_t i = 0; i < 3; ++i) {
            worst_offset = std::max(worst_offset, std::fabs(s.offset_g[i] - sim.offset_g[i]));
            worst_scale =
                std::max(worst_scale, std::fabs(s.sensitivity[i][i] / sim.matrix[i][i] - 1.0));
            worst_gyro =
                std::max(worst_gyro, std::fabs(s.gyro_bias_dps[i] - sim.mean_gyro_bias_dps[i]));
            // The board's gyro bias (its first still second) against the model's mean bias.
            EXPECT_NEAR(s.gyro_bias_dps[i], sim.mean_gyro_bias_dps[i], 0.05) << seed;
        }
        std::printf("board seed %llu: offset error %.3f mg, scale error %.4f %%, gyro bias error "
                    "%.4f deg/s\n",
                    static_cast<unsigned long long>(seed), worst_offset * 1e3, worst_scale * 1e2,
                    worst_gyro);
    }
}

TEST(CalibrationBoard, ReportsTheMissingFaces) {
    const Simulated sim = six_position(3, 7, 20.0);
    const cal::Solution s = cal::solve_board(sim.capture, cal::detect_poses(sim.capture));
    ASSERT_FALSE(s.ok);
    EXPECT_EQ(s.error, "missing poses: -x up -y up -z up");
}

TEST(CalibrationBoard, CommandsNameEveryValueInTheRecordsOrder) {
    mpu6050::CalibrationQ24 c;
    c.accel_offset[1] = -5;
    c.gyro_gain[2][1] = 77;
    const std::string text = cal::board_commands(c);
    EXPECT_EQ(text.substr(0, 31), "cal ao0 0\ncal ao1 -5\ncal ao2 0\n");
    EXPECT_NE(text.find("\ncal ag00 16777216\ncal ag01 0\n"), std::string::npos);
    EXPECT_NE(text.find("\ncal gg21 77\ncal gg22 16777216\n"), std::string::npos);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 24);
}

TEST(CalibrationFit, FindsTheOffsetsAndScalesFromRandomPosesAlone) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const Simulated sim = six_position(seed, 200 + seed);
        std::vector<cal::Pose> random;
        for (const cal::Pose& p : cal::detect_poses(sim.capture)) {
            // The random poses come after the rest and the five face moves (35 s).
            if (static_cast<double>(p.first) / sim.capture.sample_rate_hz > 35.0) {
                random.push_back(p);
            }
        }
        ASSERT_GE(random.size(), 12U) << "seed " << seed;
        const cal::Solution s = cal::solve(random, cal::Method::Fit);
        expect_matches_truth(s, sim, "fit", seed);
        double worst_offset = 0.0;
        double worst_scale = 0.0;
        for (std::size_t i = 0; i < 3 && s.ok; ++i) {
            worst_offset = std::max(worst_offset, std::fabs(s.offset_g[i] - sim.offset_g[i]));
            worst_scale =
                std::max(worst_scale, std::fabs(s.sensitivity[i][i] / sim.matrix[i][i] - 1.0));
        }
        std::printf("fit seed %llu (%zu poses): offset error %.3f mg, scale error %.4f %%\n",
                    static_cast<unsigned long long>(seed), random.size(), worst_offset * 1e3,
                    worst_scale * 1e2);
        for (const double r : s.residual_mg) {
            EXPECT_LT(std::fabs(r), 1.0) << "seed " << seed;
        }
    }
}

TEST(CalibrationGyro, TheBiasIsTheMeanRateOverTheStillPoses) {
    const Simulated sim = six_position(3, 303);
    const cal::Solution s = cal::solve(cal::detect_poses(sim.capture), cal::Method::SixPosition);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.gyro_bias_dps[i], sim.mean_gyro_bias_dps[i], 0.03) << "axis " << i;
    }
}

TEST(CalibrationGyro, TheGainFromTheMovesBetweenPosesIsTheSimulatorsSensitivity) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const Simulated sim = six_position(seed, 400 + seed);
        const auto poses = cal::detect_poses(sim.capture);
        cal::Solution s = cal::solve(poses, cal::Method::SixPosition);
        ASSERT_TRUE(s.ok) << s.error;
        cal::solve_gyro_gain(sim.capture, poses, s);
        ASSERT_TRUE(s.gyro_gain_fitted) << s.gyro_note;
        EXPECT_EQ(s.move_residual_deg.size(), 17U);
        double worst = 0.0;
        for (std::size_t i = 0; i < 3; ++i) {
            EXPECT_NEAR(s.gyro_sensitivity[i][i] / sim.gyro_matrix[i][i], 1.0, 2e-3)
                << "seed " << seed << " axis " << i;
            worst =
                std::max(worst, std::fabs(s.gyro_sensitivity[i][i] / sim.gyro_matrix[i][i] - 1.0));
            for (std::size_t j = 0; j < 3; ++j) {
                EXPECT_NEAR(s.gyro_sensitivity[i][j], sim.gyro_matrix[i][j], 2e-3)
                    << "seed " << seed << " (" << i << ", " << j << ")";
            }
        }
        std::printf("gyro gain seed %llu: scale error %.4f %%\n",
                    static_cast<unsigned long long>(seed), worst * 1e2);
    }
}

TEST(CalibrationGyro, TooFewMovesLeaveTheGainAtTheIdentityAndSaySo) {
    const Simulated sim = six_position(1, 7, 20.0);
    const auto poses = cal::detect_poses(sim.capture);
    cal::Solution s = cal::solve(poses, cal::Method::SixPosition);
    s.ok = true; // as if the accelerometer were solved (uncorrected): the gyro needs moves
    s.gain = cal::Mat{cal::Vec{1, 0, 0}, cal::Vec{0, 1, 0}, cal::Vec{0, 0, 1}};
    cal::solve_gyro_gain(sim.capture, poses, s);
    EXPECT_FALSE(s.gyro_gain_fitted);
    EXPECT_EQ(s.gyro_note, "gyro gain left at the identity: 2 moves between still poses, at "
                           "least 6 needed");
    EXPECT_EQ(s.gyro_gain[0][0], 1.0);
}

TEST(CalibrationSixPosition, ReportsTheMissingFaces) {
    // Rest (+z), +x and +y by 20 s: -x, -y and -z are missing.
    const Simulated sim = six_position(1, 7, 20.0);
    const auto poses = cal::detect_poses(sim.capture);
    ASSERT_EQ(poses.size(), 3U);
    const cal::Solution s = cal::solve(poses, cal::Method::SixPosition);
    EXPECT_FALSE(s.ok);
    EXPECT_EQ(s.missing, (std::vector<int>{1, 3, 5}));
    EXPECT_EQ(s.error, "missing poses: -x up -y up -z up");
}

TEST(CalibrationDetect, AConstantRotationHasNoStillPose) {
    imu_sim::ScenarioOptions o;
    o.name = "rotate-x";
    o.duration_s = 10.0;
    o.rest_s = 0.0;
    const auto g = imu_sim::generate(o, imu_sim::SensorModelConfig{});
    const auto poses = cal::detect_poses(cal::capture_from_samples(g.file));
    EXPECT_TRUE(poses.empty());
    EXPECT_NE(cal::solve(poses, cal::Method::Fit).error.find("no still pose"), std::string::npos);
}

TEST(CalibrationFit, TooFewPosesIsAnErrorThatSaysHowMany) {
    const Simulated sim = six_position(1, 7, 20.0);
    const cal::Solution s = cal::solve(cal::detect_poses(sim.capture), cal::Method::Fit);
    EXPECT_FALSE(s.ok);
    EXPECT_EQ(s.error, "a fit needs at least 9 still poses in different orientations, found 3");
}

TEST(CalibrationFile, RoundTripsThroughItsJson) {
    const Simulated sim = six_position(2, 12);
    const cal::Solution s = cal::solve(cal::detect_poses(sim.capture), cal::Method::SixPosition);
    ASSERT_TRUE(s.ok) << s.error;
    std::string error;
    const auto c =
        cal::parse_calibration(cal::to_json(s, cal::Method::SixPosition), "cal.json", error);
    ASSERT_TRUE(c) << error;
    const mpu6050::SensorCalibration want = s.to_driver();
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(c->accel_offset_g[i], want.accel_offset_g[i], 1e-8);
        EXPECT_NEAR(c->gyro_offset_rad_s[i], want.gyro_offset_rad_s[i], 1e-8);
        for (int j = 0; j < 3; ++j) {
            // Nine digits of the double solution, read back as float: within one float ulp.
            EXPECT_NEAR(c->accel_gain[i][j], want.accel_gain[i][j], 2.5e-7);
            EXPECT_NEAR(c->gyro_gain[i][j], want.gyro_gain[i][j], 2.5e-7);
        }
    }
}

TEST(CalibrationFile, MalformedFilesAreErrorsNamingTheFileAndLine) {
    const char* const header = "{\n  \"format\": \"imu-sim calibration\",\n";
    const struct {
        std::string text;
        std::string error;
    } cases[] = {
        {"", "cal.json:1: expected a value, found the end of the file"},
        {"[1, 2, 3]", "cal.json:1: expected a JSON object"},
        {"{\"format\": \"other\"}", "cal.json:1: expected \"format\": \"imu-sim calibration\""},
        {std::string(header) + "  \"accel_offset_g\": [1, 2],\n  \"accel_gain\": [], "
                               "\"gyro_offset_dps\": [0, 0, 0]}",
         "cal.json:3: \"accel_offset_g\": expected an array of 3 finite numbers"},
        {std::string(header) + "  \"accel_offset_g\": [0, 0, 0]\n}",
         "cal.json: expected a member \"accel_gain\""},
        {std::string(header) + "  \"accel_offset_g\": [0, 0, 0],,\n}",
         "cal.json:3: expected a member name in quotes, found ',\\x0A}'"},
        {std::string(header) + "  \"accel_offset_g\": [0, 0, 0], \"accel_gain\": [[1, 0, 0], "
                               "[0, 1, 0]], \"gyro_offset_dps\": [0, 0, 0]}",
         "cal.json:3: \"accel_gain\": expected 3 rows of 3 numbers"},
    };
    for (const auto& c : cases) {
        std::string error;
        EXPECT_FALSE(cal::parse_calibration(c.text, "cal.json", error)) << c.text;
        EXPECT_EQ(error, c.error) << c.text;
    }
    std::string error;
    EXPECT_FALSE(cal::read_calibration_file("/nonexistent/cal.json", error));
    EXPECT_EQ(error.rfind("/nonexistent/cal.json", 0), 0U) << error;
}

TEST(CalibrationReal, TheGyroBiasOfTheUnmovedMpu6050RecordingIsTheStatedOne) {
    // tests/data/mpu6050_real/README.md: "Gyro bias (4.53, 0.05, 1.12) deg/s" over the static
    // recording (two decimals: within 0.005 deg/s of the mean).
    const auto loaded =
        imu_sim::load_sample_csv(std::string(TEST_DATA_DIR) +
                                 "/mpu6050_real/sunsided_unmoved-with-x-pointing-forward.csv.gz");
    ASSERT_TRUE(loaded.file) << loaded.error;
    const auto poses = cal::detect_poses(cal::capture_from_samples(*loaded.file));
    ASSERT_FALSE(poses.empty());
    const cal::Solution s = cal::solve(poses, cal::Method::SixPosition);
    EXPECT_NEAR(s.gyro_bias_dps[0], 4.53, 0.005);
    EXPECT_NEAR(s.gyro_bias_dps[1], 0.05, 0.005);
    EXPECT_NEAR(s.gyro_bias_dps[2], 1.12, 0.005);
    std::size_t still = 0;
    for (const cal::Pose& p : poses) {
        still += p.count;
    }
    std::printf("sunsided unmoved: %zu poses, %zu of %zu samples still, gyro bias %.4f %.4f %.4f "
                "deg/s\n",
                poses.size(), still, loaded.file->rows.size(), s.gyro_bias_dps[0],
                s.gyro_bias_dps[1], s.gyro_bias_dps[2]);
    // One face only (z, logged sign-inverted): the other five are missing.
    EXPECT_EQ(s.missing.size(), 5U);
}

TEST(CalibrationBoard, TheBoardsGyroBiasOfTheRealRecordingIsTheStatedOne) {
    // The board's `cal` (one still second, integer) on the same unmoved recording: within the
    // noise of one second of samples (0.05 deg/s) of the README's (4.53, 0.05, 1.12) deg/s.
    const auto loaded =
        imu_sim::load_sample_csv(std::string(TEST_DATA_DIR) +
                                 "/mpu6050_real/sunsided_unmoved-with-x-pointing-forward.csv.gz");
    ASSERT_TRUE(loaded.file) << loaded.error;
    const cal::Capture capture = cal::capture_from_samples(*loaded.file);
    const cal::Solution s = cal::solve_board(capture, cal::detect_poses(capture));
    EXPECT_NEAR(s.gyro_bias_dps[0], 4.53, 0.05);
    EXPECT_NEAR(s.gyro_bias_dps[1], 0.05, 0.05);
    EXPECT_NEAR(s.gyro_bias_dps[2], 1.12, 0.05);
    std::printf("sunsided unmoved, board method: gyro bias %.4f %.4f %.4f deg/s\n",
                s.gyro_bias_dps[0], s.gyro_bias_dps[1], s.gyro_bias_dps[2]);
    EXPECT_EQ(s.missing.size(), 5U);
}

} // namespace
