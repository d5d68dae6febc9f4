#pragma once
// The accelerometer offset registers of the sensor as `cal chip` uses them (docs/calibration.md,
// "The sensor's own registers"): a change from the part's factory trim, kept here and written
// again after every reset of the part, which reloads its factory values. The factory trim is read
// once per bring-up (health().reinits says which); the change is even, so bit 0 (the part's own)
// stays as it is. The driver (Mpu6050::read_accel_offsets / write_accel_offsets) knows the
// family's addresses; this keeps what the application put there.
#include <cstdint>

#include "drivers/mpu6050/calibration.hpp"
#include "drivers/mpu6050/errors.hpp"

namespace app {

inline bool any_nonzero(const std::int16_t (&v)[3]) {
    return v[0] != 0 || v[1] != 0 || v[2] != 0;
}

class AccelOffsetRegisters {
  public:
    /// The registers at factory trim + delta; on success delta is the change kept.
    template <class Sensor> mpu6050::Status apply(Sensor& sensor, const std::int16_t (&delta)[3]) {
        const std::uint32_t reinits = sensor.health().reinits;
        if (!have_factory_ || factory_reinits_ != reinits) {
            if (!any_nonzero(delta) && !any_nonzero(delta_)) {
                return {}; // nothing in the registers and nothing to put there
            }
            if (const auto s = sensor.read_accel_offsets(factory_); !s.ok()) {
                return s;
            }
            have_factory_ = true;
            factory_reinits_ = reinits;
        }
        std::int16_t values[3] = {0, 0, 0};
        for (unsigned i = 0; i < 3U; ++i) {
            const std::int32_t f = factory_[i];
            const std::int32_t moved = (mpu6050::saturate16(f + delta[i]) & ~1) | (f & 1);
            values[i] = static_cast<std::int16_t>(moved);
        }
        if (const auto s = sensor.write_accel_offsets(values); !s.ok()) {
            return s;
        }
        for (unsigned i = 0; i < 3U; ++i) {
            delta_[i] = delta[i];
        }
        applied_reinits_ = reinits;
        return {};
    }

    /// True when a change is kept and the sensor was reset since it was written.
    template <class Sensor> [[nodiscard]] bool needs_rewrite(const Sensor& sensor) const {
        return any_nonzero(delta_) && sensor.health().reinits != applied_reinits_;
    }

    /// The kept change written again (after a reset of the part).
    template <class Sensor> mpu6050::Status rewrite(Sensor& sensor) {
        const std::int16_t delta[3] = {delta_[0], delta_[1], delta_[2]};
        return apply(sensor, delta);
    }

    /// Forgets the change without writing (the caller corrects the samples instead).
    void drop() {
        for (std::int16_t& d : delta_) {
            d = 0;
        }
    }

    /// The change from the factory trim (+-16 g LSB, even), chip axes.
    [[nodiscard]] const std::int16_t (&delta() const)[3] { return delta_; }

  private:
    std::int16_t delta_[3] = {0, 0, 0};
    std::int16_t factory_[3] = {0, 0, 0};
    bool have_factory_ = false;
    std::uint32_t factory_reinits_ = 0;
    std::uint32_t applied_reinits_ = 0;
};

} // namespace app
