#pragma once
// Synthetic motion scenarios for `imu-sim gen`: the true orientation (sensor -> earth, ENU, the
// convention of fusion/quaternion.hpp), body angular rate and the earth-frame linear
// acceleration of the sensor at any time. Each scenario is seeded and reproducible.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fusion/quaternion.hpp"
#include "fusion/vector3.hpp"

namespace imu_sim {

struct MotionState {
    fusion::Quaternion<double> q;        ///< sensor -> earth
    fusion::Vec3<double> gyro_rad_s;     ///< body angular rate, sensor frame (q' = q (0, w) / 2)
    fusion::Vec3<double> accel_lin_mps2; ///< linear acceleration, earth frame (gravity excluded)
};

class Motion {
  public:
    virtual ~Motion() = default;
    [[nodiscard]] virtual MotionState at(double t_s) const = 0;
};

struct ScenarioOptions {
    std::string name;
    double duration_s = 30.0;
    std::uint64_t seed = 1;
    double rest_s = 2.0;    ///< rest at the start of every scenario (filters converge there)
    double rate_dps = 90.0; ///< rotate-x/y/z: the constant rate
    double roll_deg = 0.0;  ///< static/shake: tilt (applied as extrinsic x then y)
    double pitch_deg = 0.0;
    bool tilt_given = false; ///< false: static/shake draw a random tilt from the seed
};

struct ScenarioInfo {
    const char* name;
    const char* summary;
};

/// Every scenario name with a one-line description (for --help).
const std::vector<ScenarioInfo>& scenarios();

/// The scenario, or nullptr with `error` set when the name is unknown.
std::unique_ptr<Motion> make_motion(const ScenarioOptions& options, std::string& error);

} // namespace imu_sim
