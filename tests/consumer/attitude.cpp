// attitude.cpp: the MPU-6050 driver and the robust filter over the platform's I2C functions.
#include "attitude.hpp"

#include "drivers/mpu6050/mpu6050.hpp"
#include "fusion/filter/robust.hpp"
#include "platform.h"

namespace {
hal::I2cStatus to_status(int rc) {
    switch (rc) {
    case 0: return {};
    case 1: return hal::Err{hal::I2cError::AddressNack};
    case 2: return hal::Err{hal::I2cError::Timeout};
    default: return hal::Err{hal::I2cError::BusBusy};
    }
}
struct Bus { // what hal::is_i2c_bus asks for (hal/i2c.hpp)
    hal::I2cStatus write(std::uint8_t addr7, const std::uint8_t* tx, std::size_t n) {
        return to_status(platform_i2c_write(addr7, tx, n));
    }
    hal::I2cStatus write_read(std::uint8_t addr7, const std::uint8_t* tx, std::size_t ntx,
                              std::uint8_t* rx, std::size_t nrx) {
        return to_status(platform_i2c_write_read(addr7, tx, ntx, rx, nrx));
    }
    hal::I2cStatus recover() { return hal::Err{hal::I2cError::BusBusy}; } // not offered here
};
struct Clock { // what hal::is_clock asks for (hal/clock.hpp)
    std::uint64_t now_us() { return platform_micros(); }
    void delay_us(std::uint32_t us) { platform_delay_us(us); }
};

Bus bus;
Clock clock;
mpu6050::Mpu6050<Bus, Clock> imu{bus, clock, mpu6050::Config{}}; // 0x68, 200 Hz, +-4 g
fusion::filter::Robust<float> filter;
std::uint64_t last_us = 0;
} // namespace

bool attitude_start() {
    return imu.init().ok();
}

bool attitude_step(float (&wxyz)[4]) {
    const auto sample = imu.read(); // one 14-byte burst read
    if (!sample.ok()) {
        return false; // counted in imu.health(); the driver re-initialises after repeated faults
    }
    const std::uint64_t t = sample.value().t_us;
    const float dt_s = last_us == 0 ? 0.005F : static_cast<float>(t - last_us) * 1e-6F;
    last_us = t;
    filter.update(sample.value().gyro_rad_s(), sample.value().accel_g(), dt_s);
    const auto& q = filter.quaternion();
    wxyz[0] = q.w;
    wxyz[1] = q.x;
    wxyz[2] = q.y;
    wxyz[3] = q.z;
    return true;
}
