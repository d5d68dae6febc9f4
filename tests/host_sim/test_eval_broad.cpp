// The accuracy table on the eight BROAD DEV trials (tests/data/broad/README.md): classic
// reproduces the README's Madgwick beta = 0.033 figures within 0.1 deg; robust is no worse than
// 1.1 times VQF 6D on any trial and beats VQF's mean (0.776 deg) with a mean of at most 0.65 deg
// (the target; robust is at 0.641, the docs/accuracy.md table); robust-fixed is within 0.02 deg
// of robust.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "host_sim/lib/eval.hpp"

namespace {

struct Trial {
    const char* file;
    double classic_readme; ///< "Madgwick beta=0.033" column of the README
    double vqf_readme;     ///< "VQF 6D" column of the README
};
const Trial kTrials[] = {
    {"broad_02_undisturbed_slow_rotation_B.csv.gz", 0.604, 0.429},
    {"broad_08_undisturbed_fast_rotation_with_breaks_A.csv.gz", 2.793, 1.764},
    {"broad_15_undisturbed_fast_translation_A.csv.gz", 3.280, 0.469},
    {"broad_21_undisturbed_fast_combined.csv.gz", 3.786, 1.716},
    {"broad_24_disturbed_tapping_A.csv.gz", 1.306, 0.607},
    {"broad_27_disturbed_phone_vibration_B.csv.gz", 3.671, 0.370},
    {"broad_12_undisturbed_slow_translation_C.csv.gz", 1.333, 0.255},
    {"broad_33_disturbed_attached_magnet_2cm.csv.gz", 1.265, 0.599},
};
constexpr double kVqfMean = 0.776;
constexpr double kTrialCount = sizeof(kTrials) / sizeof(kTrials[0]);

double rmse(const imu_sim::SampleFile& f, imu_sim::FilterKind kind) {
    imu_sim::FilterOptions o;
    o.kind = kind;
    const auto rep = imu_sim::replay_samples(f, o);
    EXPECT_TRUE(rep.error.empty()) << rep.error;
    const auto r = imu_sim::evaluate(f, rep.rows);
    EXPECT_TRUE(r.error.empty()) << r.error;
    return r.incl_rmse_deg;
}

TEST(BroadAccuracy, EightTrialTableMeetsTheTargets) {
    double robust_sum = 0.0;
    for (const Trial& t : kTrials) {
        const auto loaded =
            imu_sim::load_sample_csv(std::string(TEST_DATA_DIR) + "/broad/" + t.file);
        ASSERT_TRUE(loaded.file) << loaded.error;
        const double classic = rmse(*loaded.file, imu_sim::FilterKind::Classic);
        const double robust = rmse(*loaded.file, imu_sim::FilterKind::Robust);
        const double classic_fixed = rmse(*loaded.file, imu_sim::FilterKind::ClassicFixed);
        const double robust_fixed = rmse(*loaded.file, imu_sim::FilterKind::RobustFixed);
        std::printf("%-58s classic %.4f robust %.4f classic-fixed %.4f robust-fixed %.4f\n", t.file,
                    classic, robust, classic_fixed, robust_fixed);
        EXPECT_NEAR(classic, t.classic_readme, 0.1) << t.file;
        EXPECT_NEAR(classic_fixed, t.classic_readme, 0.1) << t.file;
        EXPECT_LE(robust, t.classic_readme) << t.file;
        EXPECT_LE(robust, 1.1 * t.vqf_readme) << t.file;
        EXPECT_NEAR(robust_fixed, robust, 0.02) << t.file;
        robust_sum += robust;
    }
    const double mean = robust_sum / kTrialCount;
    std::printf("robust mean %.4f deg (VQF %.3f)\n", mean, kVqfMean);
    EXPECT_LT(mean, kVqfMean);
    EXPECT_LE(mean, 0.65);
}

TEST(BroadAccuracy, ClassicOnTrial02MatchesTheIndependentFloat64Figure) {
    // README cross-check column "Madgwick f64 beta=0.033": 0.606 (exact sqrt, as here).
    const auto loaded = imu_sim::load_sample_csv(
        std::string(TEST_DATA_DIR) + "/broad/broad_02_undisturbed_slow_rotation_B.csv.gz");
    ASSERT_TRUE(loaded.file) << loaded.error;
    EXPECT_NEAR(rmse(*loaded.file, imu_sim::FilterKind::Classic), 0.606, 0.001);
}

} // namespace
