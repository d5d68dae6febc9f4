#pragma once
// The sensor's calibration model, applied to a sample's physical units before the filter:
//   accel_corrected_g = gain * (accel_g - accel_offset_g)   (gain: 3 x 3, the inverse of the
//                                                             sensitivity matrix, cross-axis terms
//                                                             off the diagonal)
//   gyro_corrected    = gyro_gain * (gyro_rad_s - gyro_offset_rad_s)
// The accelerometer model is the one of a six-position calibration (STMicroelectronics AN4508,
// "Parameters and calibration of a low-g 3-axis accelerometer", section 5: offset and a 3 x 3
// matrix from the readings with each axis up and down); the gyro's the same shape, its gain
// found from the moves between still poses (Tedaldi, Pretto, Menegatti, "A robust and easy to
// implement method for IMU calibration without external equipments", ICRA 2014). The host
// solvers that compute it live
// in host_sim/lib/calibration_solve.hpp.
//
// Two ways to use it, both header-only and freestanding:
// - NoCalibration: the raw conversion of sample.hpp, unchanged (the default of the application
//   loop): every existing output stays bit-identical and no code is added to an image.
// - CalibrationModel<T> (T = float or fusion::fixed::Q24): the parameters in T, ready to apply;
//   an identity model returns the raw conversion unchanged too.
#include <cstdint>
#include <type_traits>

#include "drivers/mpu6050/sample.hpp"
#include "fusion/fixed/q.hpp"
#include "fusion/vector3.hpp"

namespace mpu6050 {

/// The calibration in natural units (what a calibration file stores; chip axes).
struct SensorCalibration {
    float accel_offset_g[3] = {0.0f, 0.0f, 0.0f};
    /// Row-major correction matrix, applied after subtracting the offset.
    float accel_gain[3][3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
    float gyro_offset_rad_s[3] = {0.0f, 0.0f, 0.0f};
    /// Row-major correction matrix, applied after subtracting the offset.
    float gyro_gain[3][3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
};

/// The same model in Q7.24 integers (g, rad/s; 1.0 = 2^24): what a board measures, stores in
/// its calibration record (firmware/app/calibration_record.hpp) and applies, in every build.
struct CalibrationQ24 {
    static constexpr std::int32_t kOne = std::int32_t{1} << 24;
    std::int32_t accel_offset[3] = {0, 0, 0};
    std::int32_t accel_gain[3][3] = {{kOne, 0, 0}, {0, kOne, 0}, {0, 0, kOne}};
    std::int32_t gyro_offset[3] = {0, 0, 0};
    std::int32_t gyro_gain[3][3] = {{kOne, 0, 0}, {0, kOne, 0}, {0, 0, kOne}};

    [[nodiscard]] constexpr bool is_identity() const {
        for (unsigned i = 0; i < 3; ++i) {
            if (accel_offset[i] != 0 || gyro_offset[i] != 0) {
                return false;
            }
            for (unsigned j = 0; j < 3; ++j) {
                const std::int32_t one = i == j ? kOne : 0;
                if (accel_gain[i][j] != one || gyro_gain[i][j] != one) {
                    return false;
                }
            }
        }
        return true;
    }
};

/// The identity: a sample's physical units exactly as sample.hpp converts them.
struct NoCalibration {
    template <class T> [[nodiscard]] constexpr fusion::Vec3<T> accel(const Sample& s) const {
        return s.accel<T>();
    }
    template <class T> [[nodiscard]] constexpr fusion::Vec3<T> gyro(const Sample& s) const {
        return s.gyro<T>();
    }
};

/// A SensorCalibration in the filter's scalar type. For fixed::Q24 build it in a constant
/// expression or on the host (the conversion uses double); applying it is integer-only.
template <class T> struct CalibrationModel {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, fusion::fixed::Q24>,
                  "float or fixed::Q24");
    /// gain * (v - offset), in T.
    struct Affine {
        T gain[3][3]{};
        T offset[3]{};
        [[nodiscard]] constexpr fusion::Vec3<T> apply(const fusion::Vec3<T>& v) const {
            const T d[3] = {v.x - offset[0], v.y - offset[1], v.z - offset[2]};
            T out[3]{};
            for (unsigned i = 0; i < 3; ++i) {
                out[i] = gain[i][0] * d[0] + gain[i][1] * d[1] + gain[i][2] * d[2];
            }
            return {out[0], out[1], out[2]};
        }
    };
    Affine accel_correction{}; ///< g
    Affine gyro_correction{};  ///< rad/s
    bool identity = true;      ///< true: accel() and gyro() return the raw conversion unchanged

    [[nodiscard]] static constexpr CalibrationModel from(const SensorCalibration& c) {
        CalibrationModel m;
        m.identity = true;
        for (unsigned i = 0; i < 3; ++i) {
            m.accel_correction.offset[i] = of(c.accel_offset_g[i]);
            m.gyro_correction.offset[i] = of(c.gyro_offset_rad_s[i]);
            m.identity =
                m.identity && is_zero(c.accel_offset_g[i]) && is_zero(c.gyro_offset_rad_s[i]);
            for (unsigned j = 0; j < 3; ++j) {
                m.accel_correction.gain[i][j] = of(c.accel_gain[i][j]);
                m.gyro_correction.gain[i][j] = of(c.gyro_gain[i][j]);
                const float one = i == j ? 1.0f : 0.0f;
                m.identity = m.identity && is_zero(c.accel_gain[i][j] - one) &&
                             is_zero(c.gyro_gain[i][j] - one);
            }
        }
        return m;
    }

    /// The record's integers in T: Q24 as they are; float by one conversion and a multiply by
    /// 2^-24 (exact), so a value rounds to float's 24-bit mantissa only (1 in 2^24 of a gain).
    [[nodiscard]] static constexpr CalibrationModel from_q24(const CalibrationQ24& c) {
        CalibrationModel m;
        m.identity = c.is_identity();
        for (unsigned i = 0; i < 3; ++i) {
            m.accel_correction.offset[i] = of_q24(c.accel_offset[i]);
            m.gyro_correction.offset[i] = of_q24(c.gyro_offset[i]);
            for (unsigned j = 0; j < 3; ++j) {
                m.accel_correction.gain[i][j] = of_q24(c.accel_gain[i][j]);
                m.gyro_correction.gain[i][j] = of_q24(c.gyro_gain[i][j]);
            }
        }
        return m;
    }

    /// Corrected specific force, g.
    [[nodiscard]] constexpr fusion::Vec3<T> accel(const Sample& s) const {
        const fusion::Vec3<T> a = s.accel<T>();
        if (identity) {
            return a;
        }
        return accel_correction.apply(a);
    }
    /// Corrected angular rate, rad/s.
    [[nodiscard]] constexpr fusion::Vec3<T> gyro(const Sample& s) const {
        const fusion::Vec3<T> g = s.gyro<T>();
        if (identity) {
            return g;
        }
        return gyro_correction.apply(g);
    }
    /// The same, under the names the application loop calls (NoCalibration's interface).
    template <class U> [[nodiscard]] constexpr fusion::Vec3<T> accel(const Sample& s) const {
        static_assert(std::is_same_v<U, T>, "a model applies in its own scalar type");
        return accel(s);
    }
    template <class U> [[nodiscard]] constexpr fusion::Vec3<T> gyro(const Sample& s) const {
        static_assert(std::is_same_v<U, T>, "a model applies in its own scalar type");
        return gyro(s);
    }

  private:
    static constexpr T of_q24(std::int32_t raw) {
        if constexpr (std::is_same_v<T, float>) {
            return static_cast<float>(raw) * (1.0f / 16777216.0f);
        } else {
            return T::from_raw(raw);
        }
    }
    static constexpr bool is_zero(float v) { return !(v < 0.0f) && !(v > 0.0f); }
    static constexpr T of(float v) {
        if constexpr (std::is_same_v<T, float>) {
            return v;
        } else {
            return T::from_double(static_cast<double>(v));
        }
    }
};

} // namespace mpu6050
