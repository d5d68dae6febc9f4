// The consumer test's platform: the platform_* functions over a register file that
// behaves as an MPU-6050 at rest, rolled by kRollDeg about x (gravity read as
// (0, sin r, cos r) g), and a simulated clock. main() runs the example for 10 s of samples and
// checks the estimate against that roll, then prints the last quaternion as the board's text
// line (the protocol library).
#include <cmath>
#include <cstdio>
#include <cstring>

#include "attitude.hpp"
#include "firmware/protocol/output.hpp"
#include "fusion/euler.hpp"
#include "platform.h"

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRollDeg = 30.0;
constexpr std::uint8_t kAddress = 0x68;
constexpr std::uint8_t kPwrMgmt1 = 0x6B; // RM §4.28; DEVICE_RESET is bit 7, reset value 0x40
constexpr std::uint8_t kSignalPathReset = 0x68; // RM §4.26, self-clearing
constexpr std::uint8_t kAccelXoutH = 0x3B;      // RM §4.17
constexpr std::uint8_t kWhoAmI = 0x75;          // RM §4.32, 0x68 on the MPU-6050

std::uint8_t regs[128];
std::uint64_t now_us = 0;

void put_be16(std::uint8_t reg, double value) {
    const auto v = static_cast<std::int16_t>(std::lround(value));
    regs[reg] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v) >> 8U);
    regs[reg + 1] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v) & 0xFFU);
}

void power_on() {
    std::memset(regs, 0, sizeof regs);
    regs[kPwrMgmt1] = 0x40;
    regs[kWhoAmI] = 0x68;
}

// The sample registers at the configured accelerometer range (ACCEL_CONFIG 0x1C, AFS_SEL in
// bits 4:3: 16384 LSB/g at +-2 g, halved per step, PS §6.2); gyro zero; 25 degC.
void update_sample() {
    const double lsb_per_g = 16384.0 / static_cast<double>(1U << ((regs[0x1C] >> 3U) & 3U));
    const double r = kRollDeg * kPi / 180.0;
    put_be16(kAccelXoutH, 0.0);
    put_be16(kAccelXoutH + 2, std::sin(r) * lsb_per_g);
    put_be16(kAccelXoutH + 4, std::cos(r) * lsb_per_g);
    put_be16(kAccelXoutH + 6, (25.0 - 36.53) * 340.0); // RM §4.18
    for (std::uint8_t i = 0; i < 6; ++i) {
        regs[kAccelXoutH + 8 + i] = 0;
    }
}
} // namespace

extern "C" int platform_i2c_write(std::uint8_t addr7, const std::uint8_t* data, std::size_t n) {
    if (addr7 != kAddress || n == 0) {
        return 1;
    }
    for (std::size_t i = 1; i < n; ++i) {
        const auto reg = static_cast<std::uint8_t>((data[0] + i - 1) & 0x7FU);
        regs[reg] = data[i];
        if (reg == kPwrMgmt1 && (data[i] & 0x80U) != 0) {
            power_on();
        } else if (reg == kSignalPathReset) {
            regs[reg] = 0;
        }
    }
    return 0;
}

extern "C" int platform_i2c_write_read(std::uint8_t addr7, const std::uint8_t* tx, std::size_t ntx,
                                       std::uint8_t* rx, std::size_t nrx) {
    if (addr7 != kAddress || ntx != 1) {
        return 1;
    }
    update_sample();
    for (std::size_t i = 0; i < nrx; ++i) {
        rx[i] = regs[(tx[0] + i) & 0x7FU];
    }
    return 0;
}

extern "C" std::uint64_t platform_micros() {
    return now_us;
}
extern "C" void platform_delay_us(std::uint32_t us) {
    now_us += us;
}

int main() {
    power_on();
    if (!attitude_start()) {
        std::fprintf(stderr, "consumer: the driver did not bring up the register file\n");
        return 1;
    }
    float q[4] = {1, 0, 0, 0};
    for (int i = 0; i < 2000; ++i) { // 10 s at 200 Hz
        platform_delay_us(5000);
        if (!attitude_step(q)) {
            std::fprintf(stderr, "consumer: read %d failed\n", i);
            return 1;
        }
    }
    const auto e = fusion::to_euler(fusion::EulerSequence::ZYX, fusion::EulerConvention::Intrinsic,
                                    fusion::Quaternion<float>{q[0], q[1], q[2], q[3]});
    const double roll_deg = static_cast<double>(e.angles.third) * 180.0 / kPi;
    std::uint8_t line[protocol::kMaxOutputBytes] = {};
    const std::size_t n = protocol::encode_output(
        protocol::OutputMode::Text, protocol::make_sample(1999U, 0U, q[0], q[1], q[2], q[3], 0U),
        protocol::TextOptions{}, nullptr, line);
    std::fwrite(line, 1, n, stdout);
    std::printf("roll %.3f deg (true %.1f)\n", roll_deg, kRollDeg);
    return std::fabs(roll_deg - kRollDeg) < 0.5 ? 0 : 1;
}
