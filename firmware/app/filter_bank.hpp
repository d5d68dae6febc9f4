#pragma once
// The filters an image carries, behind one small interface for the application loop: classic
// and robust over one scalar type T, float (the Cortex-M4F boards and the host) or fixed::Q24
// (the boards without an FPU: classic-fixed and robust-fixed). The samples come in physical
// units from the driver (mpu6050::Sample), in T; the bank converts nothing but dt.
// Configuration has one path, settings -> coefficients() -> filters (fusion/filter, x-io Fusion's
// shape): a float bank is configured at run time too (the `beta` command); a fixed-point bank is
// built from coefficients the board computes `constexpr`, so no float maths runs on a core
// without an FPU.
#include <cstdint>
#include <type_traits>

#include "drivers/mpu6050/sample.hpp"
#include "drivers/mpu6050/sensor_calibration.hpp"
#include "firmware/app/app_settings.hpp"
#include "firmware/app/command_types.hpp"
#include "firmware/protocol/sample.hpp"
#include "fusion/filter/classic.hpp"
#include "fusion/filter/robust.hpp"
#include "fusion/fixed/q.hpp"

namespace app {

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

template <class T> class FilterBank {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, fusion::fixed::Q24>,
                  "a filter bank is float or fixed::Q24");
    using Classic = fusion::filter::Classic<T>;
    using Robust = fusion::filter::Robust<T>;

  public:
    using Scalar = T;
    static constexpr bool kFloat = std::is_same_v<T, float>; ///< float maths allowed at run time
    static constexpr FilterChoice kClassic =
        kFloat ? FilterChoice::Classic : FilterChoice::ClassicFixed;
    static constexpr FilterChoice kRobust =
        kFloat ? FilterChoice::Robust : FilterChoice::RobustFixed;
    static constexpr FilterChoice kDefault = kRobust;

    struct Coefficients {
        typename Classic::Coefficients classic;
        typename Robust::Coefficients robust;
    };
    /// The settings in T (for fixed point call it in a constant expression: at compile time).
    static constexpr Coefficients coefficients(const FilterSettings& s) {
        return {Classic::coefficients(s.classic), Robust::coefficients(s.robust)};
    }

    explicit constexpr FilterBank(const Coefficients& c) : classic_{c.classic}, robust_{c.robust} {}

    /// False (and no change) for a filter this bank does not carry.
    bool select(FilterChoice choice) {
        if (choice != kClassic && choice != kRobust) {
            return false;
        }
        choice_ = choice;
        reset();
        return true;
    }
    [[nodiscard]] FilterChoice selected() const { return choice_; }

    /// New settings for both filters (float banks only), validated; on an error neither
    /// changes.
    fusion::filter::SettingsError configure(const FilterSettings& s) {
        static_assert(kFloat, "a fixed-point bank's coefficients are compile-time constants");
        using fusion::filter::SettingsError;
        const SettingsError c = fusion::filter::validate(s.classic);
        const SettingsError r = fusion::filter::validate(s.robust);
        if (c != SettingsError::Ok || r != SettingsError::Ok) {
            return c != SettingsError::Ok ? c : r;
        }
        (void)classic_.configure(s.classic);
        (void)robust_.configure(s.robust);
        return SettingsError::Ok;
    }

    void reset() {
        classic_.reset();
        robust_.reset();
    }

    /// One sample through the selected filter; dt in microseconds (from the sample times).
    fusion::filter::UpdateResult update(const mpu6050::Sample& s, std::uint32_t dt_us) {
        return update(s, dt_us, mpu6050::NoCalibration{});
    }
    /// The same with the sample's physical units corrected by `calibration`
    /// (drivers/mpu6050/sensor_calibration.hpp: NoCalibration or CalibrationModel<T>).
    template <class Calibration>
    fusion::filter::UpdateResult update(const mpu6050::Sample& s, std::uint32_t dt_us,
                                        const Calibration& calibration) {
        const fusion::Vec3<T> g = calibration.template gyro<T>(s);
        const fusion::Vec3<T> a = calibration.template accel<T>(s);
        const T dt = dt_of(dt_us);
        return choice_ == kClassic ? classic_.update(g, a, dt) : robust_.update(g, a, dt);
    }

    /// The quaternion for the wire (Q30, rounded and clamped) with the filter's status flags.
    [[nodiscard]] protocol::Sample output(std::uint32_t sequence, std::uint32_t time_us,
                                          std::uint8_t flags) const {
        const fusion::Quaternion<T>& q =
            choice_ == kClassic ? classic_.quaternion() : robust_.quaternion();
        const fusion::filter::Flags f = choice_ == kClassic ? classic_.flags() : robust_.flags();
        return protocol::make_sample(sequence, time_us, q.w, q.x, q.y, q.z,
                                     static_cast<std::uint8_t>(flags | protocol_flags(f)));
    }

  private:
    /// dt in T. Float: seconds. Q7.24: dt_us * 2^24 / 10^6 = (dt_us * 1099512) >> 16 (relative
    /// error 4e-7), saturated at 1 s, within the filters' 0.5 s headroom after their max_dt
    /// check rejects the rest.
    static T dt_of(std::uint32_t dt_us) {
        if constexpr (kFloat) {
            return static_cast<float>(dt_us) * 1e-6f;
        } else {
            const std::uint64_t capped = dt_us > 1'000'000U ? 1'000'000U : dt_us;
            return T::from_raw(static_cast<std::int32_t>((capped * 1099512U) >> 16));
        }
    }

    FilterChoice choice_ = kDefault;
    Classic classic_;
    Robust robust_;
};

} // namespace app
