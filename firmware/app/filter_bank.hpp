#pragma once
// The filters an image carries, behind one small interface for the application loop: the float
// cores (classic, robust) on the Cortex-M4F boards and the host, the fixed-point cores
// (classic-fixed, robust-fixed) on the boards without an FPU. Inputs are the driver's raw
// registers, converted here: float by drivers/mpu6050/convert.hpp, fixed point by integer
// multiplies (no float at run time, so the fixed images link no soft-float routine).
#include <cstdint>

#include "drivers/mpu6050/convert.hpp"
#include "drivers/mpu6050/sample.hpp"
#include "firmware/app/command_types.hpp"
#include "firmware/protocol/sample.hpp"
#include "firmware/protocol/text_line.hpp"
#include "fusion/euler.hpp"
#include "fusion/filter/classic.hpp"
#include "fusion/filter/robust.hpp"

namespace app {

/// Raw-to-Q7.24 scale for one full-scale range: q24 = (raw * mul) >> 16, mul = 2^40 * scale.
/// Computed at compile time; the run-time path is one 32x32->64 multiply and a shift.
struct FixedScale {
    std::int64_t mul;
    static constexpr FixedScale of(double si_per_lsb) {
        // si_per_lsb > 0: +0.5 and truncation round to nearest (std::llround is not constexpr).
        // NOLINTNEXTLINE(bugprone-incorrect-roundings)
        return FixedScale{static_cast<std::int64_t>(si_per_lsb * 1099511627776.0 + 0.5)};
    }
    constexpr std::int32_t apply(std::int16_t raw) const {
        const std::int64_t p = static_cast<std::int64_t>(raw) * mul;
        return static_cast<std::int32_t>((p + (std::int64_t{1} << 15)) >> 16);
    }
};

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr FixedScale kGyroScaleQ24[4] = {
    FixedScale::of(kPi / 180.0 / 131.0), FixedScale::of(kPi / 180.0 / 65.5),
    FixedScale::of(kPi / 180.0 / 32.8), FixedScale::of(kPi / 180.0 / 16.4)};
inline constexpr FixedScale kAccelScaleQ24[4] = {
    FixedScale::of(1.0 / 16384.0), FixedScale::of(1.0 / 8192.0), FixedScale::of(1.0 / 4096.0),
    FixedScale::of(1.0 / 2048.0)};

struct SensorRanges {
    mpu6050::GyroRange gyro;
    mpu6050::AccelRange accel;
};

/// Status flags of the filter for the output protocol (protocol::status bits).
constexpr std::uint8_t protocol_flags(const fusion::filter::Flags& f) {
    std::uint8_t flags = 0;
    if (f.initialising || f.recovering) {
        flags = static_cast<std::uint8_t>(flags | protocol::status::kStartup);
    }
    if (f.accel_rejected) {
        flags = static_cast<std::uint8_t>(flags | protocol::status::kAccelIgnored);
    }
    return flags;
}

/// Float cores: classic and robust (the default).
class FloatFilters {
  public:
    static constexpr FilterChoice kDefault = FilterChoice::Robust;
    static constexpr bool kFloat = true; ///< float maths allowed (gyro calibration, beta)

    /// False (and no change) for a filter this image does not carry.
    bool select(FilterChoice choice) {
        if (choice != FilterChoice::Classic && choice != FilterChoice::Robust) {
            return false;
        }
        choice_ = choice;
        reset();
        return true;
    }
    [[nodiscard]] FilterChoice selected() const { return choice_; }

    /// New gain for the selected filter, the other settings at their defaults (the only ones
    /// this image runs); the filter validates it. False when rejected. The settings are built
    /// from constants here rather than kept in members, so the compiler folds validate() and
    /// coefficients() down to the beta-dependent parts.
    bool set_beta(float beta) {
        using fusion::filter::SettingsError;
        return (choice_ == FilterChoice::Classic ? classic_.set_beta(beta)
                                                 : robust_.set_beta(beta)) == SettingsError::ok;
    }
    void reset() {
        classic_.reset();
        robust_.reset();
    }

    fusion::filter::UpdateResult update(const mpu6050::RawSample& raw, SensorRanges r,
                                        std::uint32_t dt_us) {
        const fusion::Vec3<float> g{mpu6050::gyro_rad_s(raw.gyro[0], r.gyro),
                                    mpu6050::gyro_rad_s(raw.gyro[1], r.gyro),
                                    mpu6050::gyro_rad_s(raw.gyro[2], r.gyro)};
        const fusion::Vec3<float> a{mpu6050::accel_g(raw.accel[0], r.accel),
                                    mpu6050::accel_g(raw.accel[1], r.accel),
                                    mpu6050::accel_g(raw.accel[2], r.accel)};
        const float dt = static_cast<float>(dt_us) * 1e-6f;
        return choice_ == FilterChoice::Classic ? classic_.update(g, a, dt)
                                                : robust_.update(g, a, dt);
    }

    /// The quaternion for the wire (Q30, rounded and clamped) with the filter's status flags.
    [[nodiscard]] protocol::Sample output(std::uint32_t sequence, std::uint32_t time_us,
                                          std::uint8_t flags) const {
        const auto& q =
            choice_ == FilterChoice::Classic ? classic_.quaternion() : robust_.quaternion();
        const auto f = choice_ == FilterChoice::Classic ? classic_.flags() : robust_.flags();
        return protocol::make_sample(sequence, time_us, q.w, q.x, q.y, q.z,
                                     static_cast<std::uint8_t>(flags | protocol_flags(f)));
    }
    [[nodiscard]] std::uint32_t rejected() const {
        return classic_.rejected_count() + robust_.rejected_count();
    }

  private:
    // Only the gain is tunable here (set_beta): the other settings are the defaults' constants.
    FilterChoice choice_ = kDefault;
    fusion::filter::Classic<float, fusion::filter::Tunable::beta> classic_{};
    fusion::filter::Robust<float, fusion::filter::Tunable::beta> robust_{};
};

/// Fixed-point cores: classic-fixed and robust-fixed (the default), Q7.24 (fusion/fixed/q.hpp).
/// Settings are compile-time constants here: changing the gain at run time would need the
/// coefficient conversion, which is floating point.
class FixedFilters {
    using Q24 = fusion::fixed::Q24;

  public:
    static constexpr FilterChoice kDefault = FilterChoice::RobustFixed;
    static constexpr bool kFloat = false;

    bool select(FilterChoice choice) {
        if (choice != FilterChoice::ClassicFixed && choice != FilterChoice::RobustFixed) {
            return false;
        }
        choice_ = choice;
        reset();
        return true;
    }
    [[nodiscard]] FilterChoice selected() const { return choice_; }
    bool set_beta(float /*beta*/) { return false; }
    void reset() {
        classic_.reset();
        robust_.reset();
    }

    fusion::filter::UpdateResult update(const mpu6050::RawSample& raw, SensorRanges r,
                                        std::uint32_t dt_us) {
        const FixedScale gs = kGyroScaleQ24[static_cast<int>(r.gyro)];
        const FixedScale as = kAccelScaleQ24[static_cast<int>(r.accel)];
        const fusion::Vec3<Q24> g{Q24::from_raw(gs.apply(raw.gyro[0])),
                                  Q24::from_raw(gs.apply(raw.gyro[1])),
                                  Q24::from_raw(gs.apply(raw.gyro[2]))};
        const fusion::Vec3<Q24> a{Q24::from_raw(as.apply(raw.accel[0])),
                                  Q24::from_raw(as.apply(raw.accel[1])),
                                  Q24::from_raw(as.apply(raw.accel[2]))};
        // dt in Q7.24: dt_us * 2^24 / 10^6 = (dt_us * 1099512) >> 16 (relative error 4e-7),
        // saturated at the filter's 0.5 s headroom; longer gaps are rejected by max_dt anyway.
        const std::uint64_t dt_capped = dt_us > 1'000'000U ? 1'000'000U : dt_us;
        const Q24 dt = Q24::from_raw(static_cast<std::int32_t>((dt_capped * 1099512U) >> 16));
        return choice_ == FilterChoice::ClassicFixed ? classic_.update(g, a, dt)
                                                     : robust_.update(g, a, dt);
    }

    [[nodiscard]] protocol::Sample output(std::uint32_t sequence, std::uint32_t time_us,
                                          std::uint8_t flags) const {
        const auto& q =
            choice_ == FilterChoice::ClassicFixed ? classic_.quaternion() : robust_.quaternion();
        const auto f = choice_ == FilterChoice::ClassicFixed ? classic_.flags() : robust_.flags();
        protocol::Sample s{sequence,
                           time_us,
                           {to_q30(q.w), to_q30(q.x), to_q30(q.y), to_q30(q.z)},
                           static_cast<std::uint8_t>(flags | protocol_flags(f))};
        return s;
    }
    [[nodiscard]] std::uint32_t rejected() const {
        return classic_.rejected_count() + robust_.rejected_count();
    }

  private:
    /// Q7.24 -> Q30: six more fraction bits, clamped to [-1, 1] like protocol::to_q30.
    static constexpr std::int32_t to_q30(Q24 v) {
        const std::int32_t r = v.raw();
        constexpr std::int32_t one = 1 << 24;
        return r >= one ? (1 << 30) : (r <= -one ? -(1 << 30) : r * 64);
    }
    static constexpr fusion::filter::Classic<Q24>::Coefficients kClassic =
        fusion::filter::Classic<Q24>::coefficients(fusion::filter::ClassicSettings{});
    static constexpr fusion::filter::Robust<Q24>::Coefficients kRobust =
        fusion::filter::Robust<Q24>::coefficients(fusion::filter::RobustSettings{});

    FilterChoice choice_ = kDefault;
    fusion::filter::Classic<Q24> classic_{kClassic};
    fusion::filter::Robust<Q24> robust_{kRobust};
};

} // namespace app
