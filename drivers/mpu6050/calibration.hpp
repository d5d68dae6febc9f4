#pragma once
// Stillness in integers, for the calibrations at rest (every build: no float maths, so the
// fixed-point images calibrate too). A StillWindow gathers raw samples; check() says whether the
// sensor was still over them, or why not: a gyro axis spreads more than `max_gyro_spread_mdps`,
// the accelerometer magnitude spreads more than `max_accel_spread_mg`, or its mean is not 1 g
// within `max_gravity_error_mg` (which also catches a wrong accel scale, the "2x gravity" bug
// users report). Its means are the gyro bias at rest and the gravity reading of a still pose.
// Mpu6050::measure_still() and calibrate_gyro_bias() (mpu6050_calibration.hpp) run it; the gyro
// offset registers XG/YG/ZG_OFFS_USR count 32.8 LSB per deg/s (+-1000 dps LSB, docs/mpu6050.md
// "Register map").
#include <cstdint>

#include "drivers/mpu6050/convert.hpp"
#include "drivers/mpu6050/sample.hpp"

namespace mpu6050 {

enum class MotionReason : std::uint8_t { GyroSpread = 1, AccelSpread = 2, NotOneG = 3 };

struct CalibrationOptions {
    std::uint16_t samples = 200;
    std::uint16_t max_gyro_spread_mdps = 2000;
    std::uint16_t max_accel_spread_mg = 50;
    std::uint16_t max_gravity_error_mg = 100;
};

/// floor(sqrt(v)) for any 32-bit v, by bits (no float, no division).
constexpr std::uint32_t isqrt32(std::uint32_t v) {
    std::uint32_t root = 0;
    std::uint32_t bit = 1U << 30U;
    while (bit > v) {
        bit >>= 2U;
    }
    while (bit != 0U) {
        if (v >= root + bit) {
            v -= root + bit;
            root = (root >> 1U) + bit;
        } else {
            root >>= 1U;
        }
        bit >>= 2U;
    }
    return root;
}

namespace detail {
constexpr std::uint32_t times(double v, double k) {
    // v * k > 0: +0.5 and truncation round to nearest (std::lround is not constexpr).
    // NOLINTNEXTLINE(bugprone-incorrect-roundings)
    return static_cast<std::uint32_t>(v * k + 0.5);
}
} // namespace detail

/// LSB per 10 deg/s by FS_SEL: the sensitivity table (convert.hpp) times ten, exact integers.
inline constexpr std::uint32_t kGyroLsbPer10Dps[4] = {
    detail::times(kGyroLsbPerDps[0], 10.0), detail::times(kGyroLsbPerDps[1], 10.0),
    detail::times(kGyroLsbPerDps[2], 10.0), detail::times(kGyroLsbPerDps[3], 10.0)};
/// LSB per g by AFS_SEL.
inline constexpr std::uint32_t kAccelLsbPerGInt[4] = {
    detail::times(kAccelLsbPerG[0], 1.0), detail::times(kAccelLsbPerG[1], 1.0),
    detail::times(kAccelLsbPerG[2], 1.0), detail::times(kAccelLsbPerG[3], 1.0)};
static_assert(kGyroLsbPer10Dps[2] == 328 && kAccelLsbPerGInt[3] == 2048, "the table, exactly");

/// a / b rounded half away from zero (b > 0).
constexpr std::int64_t round_div(std::int64_t a, std::int64_t b) {
    return (a + (a < 0 ? -b / 2 : b / 2)) / b;
}
constexpr std::int16_t saturate16(std::int64_t v) {
    return static_cast<std::int16_t>(v > INT16_MAX ? INT16_MAX : (v < INT16_MIN ? INT16_MIN : v));
}

/// Gyro offset register units (+-1000 dps LSB: 32.8 per deg/s) that cancel a rate in rad/s:
/// -round(rate * 180 / pi * 32.8), saturated.
constexpr std::int16_t gyro_offset_units(fusion::fixed::Q24 rate_rad_s) {
    // 2^24 * pi / 180 / 32.8 = 8927.37 Q7.24 LSB per unit, as 892737 / 100.
    return saturate16(round_div(-std::int64_t{rate_rad_s.raw()} * 100, 892737));
}

/// Accelerometer offset register change (+-16 g LSB, 2048 per g) that cancels an offset in g,
/// even so that bit 0 (the part's own) is left as it is: -2 * round(offset * 1024).
constexpr std::int16_t accel_offset_delta(fusion::fixed::Q24 offset_g) {
    return saturate16(-2 * round_div(offset_g.raw(), 16384));
}

/// Q7.24 of the mean of `n` raw values summing to `sum`: one 64-bit multiply and division.
constexpr fusion::fixed::Q24 mean_q24(std::int32_t sum, std::uint32_t n, const Q24Scale& scale) {
    const std::int64_t p =
        static_cast<std::int64_t>(sum) * scale.mul / static_cast<std::int64_t>(n);
    return fusion::fixed::Q24::from_raw(
        static_cast<std::int32_t>((p + (std::int64_t{1} << 15)) >> 16));
}

/// Minimum, maximum and sum of each gyro axis and of the accelerometer magnitude over a run of
/// samples (at most 65535; 32-bit sums cannot overflow there).
class StillWindow {
  public:
    void add(const RawSample& r) {
        std::uint32_t n2 = 0;
        for (unsigned i = 0; i < 3U; ++i) {
            gmin_[i] = r.gyro[i] < gmin_[i] ? r.gyro[i] : gmin_[i];
            gmax_[i] = r.gyro[i] > gmax_[i] ? r.gyro[i] : gmax_[i];
            gsum_[i] += r.gyro[i];
            asum_[i] += r.accel[i];
            const std::int32_t a = r.accel[i];
            n2 += static_cast<std::uint32_t>(a * a); // at most 3 * 2^30: fits 32 bits
        }
        const std::uint32_t norm = isqrt32(n2);
        nmin_ = norm < nmin_ ? norm : nmin_;
        nmax_ = norm > nmax_ ? norm : nmax_;
        nsum_ += norm;
        ++count_;
    }
    void clear() { *this = StillWindow{}; }

    [[nodiscard]] std::uint16_t count() const { return count_; }

    /// Still over the window, or the reason it was not (with the axis of a gyro spread).
    struct Verdict {
        bool still;
        MotionReason reason; ///< when !still
        std::uint8_t axis;   ///< GyroSpread: 0, 1, 2
    };
    [[nodiscard]] Verdict check(const CalibrationOptions& o, GyroRange gyro,
                                AccelRange accel) const {
        const std::uint32_t g10 = kGyroLsbPer10Dps[static_cast<std::uint8_t>(gyro) & 3U];
        const std::uint32_t a1 = kAccelLsbPerGInt[static_cast<std::uint8_t>(accel) & 3U];
        for (std::uint8_t i = 0; i < 3U; ++i) {
            const auto spread = static_cast<std::uint32_t>(gmax_[i] - gmin_[i]);
            // spread / (g10 / 10) deg/s > mdps / 1000, in integers (at most 65535 * 10000).
            if (count_ == 0U || spread * 10000U > std::uint32_t{o.max_gyro_spread_mdps} * g10) {
                return {false, MotionReason::GyroSpread, i};
            }
        }
        if ((nmax_ - nmin_) * 1000U > std::uint32_t{o.max_accel_spread_mg} * a1) {
            return {false, MotionReason::AccelSpread, 0};
        }
        const std::uint32_t mean = nsum_ / count_;
        const std::uint32_t error = mean > a1 ? mean - a1 : a1 - mean;
        if (error * 1000U > std::uint32_t{o.max_gravity_error_mg} * a1) {
            return {false, MotionReason::NotOneG, 0};
        }
        return {true, MotionReason::GyroSpread, 0};
    }

    /// Mean rate of gyro axis i, rad/s, and mean specific force of accel axis i, g (Q7.24).
    [[nodiscard]] fusion::fixed::Q24 gyro_mean(unsigned i, GyroRange range) const {
        return mean_q24(gsum_[i % 3U], count_, kGyroQ24[static_cast<std::uint8_t>(range) & 3U]);
    }
    [[nodiscard]] fusion::fixed::Q24 accel_mean(unsigned i, AccelRange range) const {
        return mean_q24(asum_[i % 3U], count_, kAccelQ24[static_cast<std::uint8_t>(range) & 3U]);
    }
    /// Gyro offset register units that cancel the mean rate of axis i: -round(mean * 32.8 LSB
    /// per deg/s), saturated to int16.
    [[nodiscard]] std::int16_t offset_units(unsigned i, GyroRange range) const {
        const std::int64_t num = -static_cast<std::int64_t>(gsum_[i % 3U]) *
                                 std::int64_t{kGyroLsbPer10Dps[2]}; // 328: +-1000 dps
        const std::int64_t den = static_cast<std::int64_t>(count_) *
                                 kGyroLsbPer10Dps[static_cast<std::uint8_t>(range) & 3U];
        return saturate16(round_div(num, den));
    }

  private:
    std::int16_t gmin_[3] = {INT16_MAX, INT16_MAX, INT16_MAX};
    std::int16_t gmax_[3] = {INT16_MIN, INT16_MIN, INT16_MIN};
    std::int32_t gsum_[3] = {0, 0, 0};
    std::int32_t asum_[3] = {0, 0, 0};
    std::uint32_t nmin_ = 0xFFFFFFFFU;
    std::uint32_t nmax_ = 0;
    std::uint32_t nsum_ = 0;
    std::uint16_t count_ = 0;
};

/// What calibrate_gyro_bias() measured and wrote.
struct GyroCalibration {
    fusion::fixed::Q24 bias_rad_s[3]; ///< mean rate at rest before the new offsets (chip axes)
    std::int16_t offsets[3];          ///< the offsets now written (+-1000 dps LSB)
};

} // namespace mpu6050
