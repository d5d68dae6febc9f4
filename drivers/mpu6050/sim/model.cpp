#include "drivers/mpu6050/sim/model.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/mpu6050/registers.hpp"

namespace mpu6050::sim {

namespace reg = mpu6050;
using hal::Err;
using hal::I2cError;
using hal::I2cStatus;
using hal::host::SimClock;
using mpu6050::Reg;

namespace {

constexpr std::uint8_t R(Reg r) {
    return mpu6050::addr(r);
}

/// The accelerometer offset register of axis i on the modelled part (its WHO_AM_I's family).
std::uint8_t accel_offset_address(std::uint8_t who_am_i, unsigned i) {
    return who_am_i == 0x68 ? static_cast<std::uint8_t>(R(Reg::XA_OFFS_H) + 2 * i)
                            : static_cast<std::uint8_t>(R(Reg::XA_OFFSET_H_6500) + 3 * i);
}

/// Factory accelerometer trim of axis i (both families): 0x10+i, 0x01 (bit 0 set).
constexpr std::int16_t kFactoryAccelTrim[3] = {0x1001, 0x1101, 0x1201};

bool is_factory_register(std::uint8_t a) {
    return (a >= R(Reg::XA_OFFS_H) && a <= R(Reg::ZA_OFFS_L)) ||
           (a >= R(Reg::XA_OFFSET_H_6500) && a <= R(Reg::ZA_OFFSET_H_6500) + 1) ||
           (a >= R(Reg::SELF_TEST_X) && a <= R(Reg::SELF_TEST_A));
}

bool is_read_only(std::uint8_t a) {
    return a == R(Reg::WHO_AM_I) || a == R(Reg::INT_STATUS) ||
           (a >= R(Reg::ACCEL_XOUT_H) && a <= R(Reg::GYRO_ZOUT_L)) || a == R(Reg::FIFO_COUNTH) ||
           a == R(Reg::FIFO_COUNTL) || a == R(Reg::FIFO_R_W);
}

/// Registers that take effect while SLEEP is set (the power and reset controls).
bool writable_while_asleep(std::uint8_t a) {
    return a == R(Reg::PWR_MGMT_1) || a == R(Reg::PWR_MGMT_2) || a == R(Reg::SIGNAL_PATH_RESET) ||
           a == R(Reg::USER_CTRL);
}

// Factory-trim self-test responses (RM §4.1; docs/mpu6050.md, "Self-test"), computed with
// std::pow here so the driver's own computation is checked against an independent one.
double gyro_factory_trim_lsb(unsigned code) {
    return code == 0 ? 0.0 : 25.0 * 131.0 * std::pow(1.046, static_cast<double>(code) - 1.0);
}
double accel_factory_trim_lsb(unsigned code) {
    return code == 0
               ? 0.0
               : 4096.0 * 0.34 * std::pow(0.92 / 0.34, (static_cast<double>(code) - 1.0) / 30.0);
}

constexpr std::size_t kMaxCatchUpTicks = 100'000;

} // namespace

Model::Model(SimClock& clock, ModelOptions options) : clock_{clock}, options_{options} {
    for (std::uint8_t i = 0; i < 4; ++i) {
        regs_[R(Reg::SELF_TEST_X) + i] = options_.self_test_codes[i];
    }
    reset_registers();
}

void Model::reset_registers() {
    for (std::uint8_t a = 0; a < 128; ++a) {
        if (!is_factory_register(a)) {
            regs_[a] = mpu6050::reset_value(a);
        }
    }
    // The accelerometer offsets come back as the factory trim at every reset, whatever was
    // written to them (the family's addresses).
    for (unsigned i = 0; i < 3; ++i) {
        const std::uint8_t a = accel_offset_address(options_.who_am_i, i);
        const auto trim = static_cast<std::uint16_t>(kFactoryAccelTrim[i]);
        regs_[a] = static_cast<std::uint8_t>(trim >> 8);
        regs_[a + 1] = static_cast<std::uint8_t>(trim & 0xFFu);
    }
    fifo_.clear();
    fifo_last_ = 0;
    rebase();
}

void Model::brown_out() {
    reset_registers();
    reset_until_us_ = 0;
    ++device_resets_;
}

bool Model::resetting() const {
    return reset_until_us_ > clock_.now_us();
}

bool Model::asleep() const {
    const std::uint8_t p = regs_[R(Reg::PWR_MGMT_1)];
    return (p & reg::pwr_mgmt_1::SLEEP) != 0 ||
           (p & reg::pwr_mgmt_1::CLKSEL_MASK) == reg::pwr_mgmt_1::CLKSEL_STOP;
}

std::uint64_t Model::sample_period_us() const {
    const std::uint8_t dlpf = regs_[R(Reg::CONFIG)] & reg::config::DLPF_CFG_MASK;
    const std::uint64_t gyro_period_us = (dlpf == 0 || dlpf == 7) ? 125 : 1000; // 8 / 1 kHz
    return gyro_period_us * (1u + regs_[R(Reg::SMPLRT_DIV)]);
}

bool Model::int_pin_high() const {
    const bool active = (regs_[R(Reg::INT_STATUS)] & regs_[R(Reg::INT_ENABLE)]) != 0;
    const bool active_low = (regs_[R(Reg::INT_PIN_CFG)] & reg::int_pin_cfg::INT_LEVEL) != 0;
    return active != active_low;
}

void Model::rebase() {
    epoch_us_ = clock_.now_us();
    ticks_done_ = 0;
}

void Model::serve(std::vector<ModelSample> samples, std::vector<std::uint64_t> times_us) {
    physical_.reset();
    stream_ = std::move(samples);
    stream_times_us_ =
        times_us.size() == stream_.size() ? std::move(times_us) : std::vector<std::uint64_t>{};
    stream_start_us_ = clock_.now_us();
    served_ = 0;
    rebase();
}

void Model::set_physical(const PhysicalState& state) {
    physical_ = state;
    stream_.clear();
    stream_times_us_.clear();
    stream_start_us_ = clock_.now_us();
    served_ = 0;
    rebase();
}

bool Model::stream_finished() const {
    return !stream_.empty() && served_ >= stream_.size();
}

ModelSample Model::output_for(std::size_t index) const {
    const auto accel_range =
        static_cast<AccelRange>((regs_[R(Reg::ACCEL_CONFIG)] & reg::accel_config::AFS_SEL_MASK) >>
                                reg::accel_config::AFS_SEL_SHIFT);
    const auto gyro_range =
        static_cast<GyroRange>((regs_[R(Reg::GYRO_CONFIG)] & reg::gyro_config::FS_SEL_MASK) >>
                               reg::gyro_config::FS_SEL_SHIFT);
    const double g_lsb = static_cast<double>(gyro_lsb_per_dps(gyro_range));
    // The sensed values in LSB at the configured ranges, before offsets and self-test: the
    // physical state converted, or a stream sample (or the rest output) rescaled from its scale.
    double a_in[3];
    double g_in[3];
    std::int16_t temp = 0;
    if (index >= stream_.size() && physical_) {
        for (unsigned i = 0; i < 3; ++i) {
            a_in[i] = accel_lsb(physical_->accel_g[i], accel_range);
            g_in[i] = gyro_lsb(physical_->gyro_rad_s[i], gyro_range);
        }
        temp = raw_temperature(physical_->temp_c);
    } else {
        const ModelSample in = index < stream_.size() ? stream_[index] : options_.rest;
        const AccelRange src_accel =
            index < stream_.size() ? options_.stream_accel : AccelRange::G2;
        const GyroRange src_gyro =
            index < stream_.size() ? options_.stream_gyro : GyroRange::Dps250;
        const double a_ratio = static_cast<double>(accel_lsb_per_g(accel_range)) /
                               static_cast<double>(accel_lsb_per_g(src_accel));
        const double g_ratio = g_lsb / static_cast<double>(gyro_lsb_per_dps(src_gyro));
        const std::int16_t a_raw[3] = {in.ax, in.ay, in.az};
        const std::int16_t g_raw[3] = {in.gx, in.gy, in.gz};
        for (unsigned i = 0; i < 3; ++i) {
            a_in[i] = a_raw[i] * a_ratio;
            g_in[i] = g_raw[i] * g_ratio;
        }
        temp = in.temp;
    }

    const std::uint8_t* st = &regs_[R(Reg::SELF_TEST_X)];
    const std::uint8_t gyro_st = regs_[R(Reg::GYRO_CONFIG)];
    const std::uint8_t accel_st = regs_[R(Reg::ACCEL_CONFIG)];
    const std::uint8_t g_bits[3] = {reg::gyro_config::XG_ST, reg::gyro_config::YG_ST,
                                    reg::gyro_config::ZG_ST};
    const std::uint8_t a_bits[3] = {reg::accel_config::XA_ST, reg::accel_config::YA_ST,
                                    reg::accel_config::ZA_ST};
    std::int16_t a_out[3];
    std::int16_t g_out[3];
    for (unsigned i = 0; i < 3; ++i) {
        double a = a_in[i];
        if ((accel_st & a_bits[i]) != 0) {
            const unsigned code =
                ((unsigned{st[i]} >> 5U) << 2U) | ((unsigned{st[3]} >> (4U - 2U * i)) & 3U);
            a += accel_factory_trim_lsb(code) * options_.self_test_response *
                 static_cast<double>(mpu6050::accel_lsb_per_g(accel_range)) / 4096.0;
        }
        // A change of the accelerometer offset register from its factory trim moves the
        // output by that many +-16 g LSB (2048 per g; bit 0 is not part of the value).
        const std::uint8_t oa = accel_offset_address(options_.who_am_i, i);
        const auto trim =
            static_cast<std::int16_t>(static_cast<std::uint16_t>(regs_[oa] << 8 | regs_[oa + 1]));
        a += ((trim & ~1) - (kFactoryAccelTrim[i] & ~1)) *
             static_cast<double>(mpu6050::accel_lsb_per_g(accel_range)) / 2048.0;
        a_out[i] = saturate_lsb(a);
        const auto hi = regs_[R(Reg::XG_OFFS_USRH) + 2 * i];
        const auto lo = regs_[R(Reg::XG_OFFS_USRL) + 2 * i];
        const auto offset = static_cast<std::int16_t>(static_cast<std::uint16_t>(hi << 8 | lo));
        // User offsets are in +-1000 dps LSB (32.8 LSB/(deg/s)), added to the output.
        double g = g_in[i] + offset * (g_lsb / 32.8);
        if ((gyro_st & g_bits[i]) != 0) {
            const double ft = gyro_factory_trim_lsb(st[i] & reg::self_test::XG_TEST_MASK);
            g += (i == 1 ? -ft : ft) * options_.self_test_response * g_lsb / 131.0;
        }
        g_out[i] = saturate_lsb(g);
    }
    return {a_out[0], a_out[1], a_out[2], temp, g_out[0], g_out[1], g_out[2]};
}

void Model::sample_tick(std::size_t index) {
    const ModelSample s = output_for(index);
    const std::int16_t words[7] = {s.ax, s.ay, s.az, s.temp, s.gx, s.gy, s.gz};
    std::uint8_t* out = &regs_[R(Reg::ACCEL_XOUT_H)];
    for (std::size_t i = 0; i < 7; ++i) {
        const auto u = static_cast<std::uint16_t>(words[i]);
        out[2 * i] = static_cast<std::uint8_t>(u >> 8);
        out[2 * i + 1] = static_cast<std::uint8_t>(u & 0xFF);
    }
    if ((regs_[R(Reg::USER_CTRL)] & reg::user_ctrl::FIFO_EN) != 0) {
        const std::uint8_t en = regs_[R(Reg::FIFO_EN)];
        // Packet in register order (RM §4.6, §4.31): accel 6, temp 2, gyro x/y/z 2 each.
        const struct {
            std::uint8_t bit;
            unsigned first;
            unsigned bytes;
        } parts[] = {{reg::fifo_en::ACCEL_FIFO_EN, 0, 6},
                     {reg::fifo_en::TEMP_FIFO_EN, 6, 2},
                     {reg::fifo_en::XG_FIFO_EN, 8, 2},
                     {reg::fifo_en::YG_FIFO_EN, 10, 2},
                     {reg::fifo_en::ZG_FIFO_EN, 12, 2}};
        for (const auto& p : parts) {
            if ((en & p.bit) != 0) {
                for (unsigned b = 0; b < p.bytes; ++b) {
                    fifo_.push_back(out[p.first + b]);
                }
            }
        }
        if (fifo_.size() > mpu6050::kFifoSizeBytes) {
            fifo_.erase(fifo_.begin(), fifo_.begin() + static_cast<std::ptrdiff_t>(
                                                           fifo_.size() - mpu6050::kFifoSizeBytes));
            if ((regs_[R(Reg::INT_ENABLE)] & reg::int_enable::FIFO_OFLOW_EN) != 0) {
                regs_[R(Reg::INT_STATUS)] |= reg::int_status::FIFO_OFLOW_INT;
            }
        }
    }
    if ((regs_[R(Reg::INT_ENABLE)] & reg::int_enable::DATA_RDY_EN) != 0) {
        regs_[R(Reg::INT_STATUS)] |= reg::int_status::DATA_RDY_INT;
    }
}

void Model::update() {
    const std::uint64_t now = clock_.now_us();
    if (reset_until_us_ != 0 && now >= reset_until_us_) {
        reset_until_us_ = 0;
        regs_[R(Reg::PWR_MGMT_1)] = mpu6050::kPwrMgmt1ResetValue; // DEVICE_RESET self-clears
        rebase();
    }
    if (!stream_times_us_.empty()) {
        while (served_ < stream_.size() && stream_start_us_ + stream_times_us_[served_] <= now) {
            if (!asleep() && !resetting()) {
                sample_tick(served_);
            }
            ++served_;
        }
        return;
    }
    if (asleep() || resetting()) {
        rebase();
        return;
    }
    const std::uint64_t ticks = (now - epoch_us_) / sample_period_us();
    std::uint64_t fresh = ticks - ticks_done_;
    if (fresh > kMaxCatchUpTicks) {
        const std::uint64_t skip = fresh - kMaxCatchUpTicks;
        served_ = std::min<std::size_t>(stream_.size(), served_ + static_cast<std::size_t>(skip));
        fresh = kMaxCatchUpTicks;
    }
    ticks_done_ = ticks;
    for (std::uint64_t k = 0; k < fresh; ++k) {
        if (stream_.empty()) {
            sample_tick(0);
        } else if (served_ < stream_.size()) {
            sample_tick(served_);
            ++served_;
        }
    }
}

std::uint8_t Model::read_register(std::uint8_t a) {
    switch (a) {
    case R(Reg::WHO_AM_I): return options_.who_am_i;
    case R(Reg::INT_STATUS): {
        const std::uint8_t v = regs_[a];
        regs_[a] = 0;
        return v;
    }
    case R(Reg::FIFO_COUNTH): return static_cast<std::uint8_t>(fifo_.size() >> 8);
    case R(Reg::FIFO_COUNTL): return static_cast<std::uint8_t>(fifo_.size() & 0xFF);
    case R(Reg::FIFO_R_W):
        if (!fifo_.empty()) {
            fifo_last_ = fifo_.front();
            fifo_.pop_front();
        }
        return fifo_last_;
    default: return regs_[a];
    }
}

void Model::write_register(std::uint8_t a, std::uint8_t v) {
    if (resetting() || is_read_only(a) ||
        (options_.ignore_writes_while_asleep && asleep() && !writable_while_asleep(a))) {
        ++writes_ignored_;
        return;
    }
    switch (a) {
    case R(Reg::PWR_MGMT_1):
        if ((v & reg::pwr_mgmt_1::DEVICE_RESET) != 0) {
            reset_registers();
            regs_[a] = reg::pwr_mgmt_1::DEVICE_RESET | mpu6050::kPwrMgmt1ResetValue;
            reset_until_us_ =
                clock_.now_us() + std::max<std::uint32_t>(1, options_.reset_duration_us);
            ++device_resets_;
            return;
        }
        regs_[a] = v;
        rebase();
        return;
    case R(Reg::SIGNAL_PATH_RESET):
        std::fill(&regs_[R(Reg::ACCEL_XOUT_H)], &regs_[R(Reg::GYRO_ZOUT_L)] + 1, std::uint8_t{0});
        regs_[a] = 0; // self-clearing
        return;
    case R(Reg::USER_CTRL): {
        const std::uint8_t old = regs_[a];
        const bool fifo_off =
            (old & reg::user_ctrl::FIFO_EN) == 0 && (v & reg::user_ctrl::FIFO_EN) == 0;
        if ((v & reg::user_ctrl::FIFO_RESET) != 0 && fifo_off) {
            fifo_.clear();
        }
        if ((v & reg::user_ctrl::SIG_COND_RESET) != 0) {
            std::fill(&regs_[R(Reg::ACCEL_XOUT_H)], &regs_[R(Reg::GYRO_ZOUT_L)] + 1,
                      std::uint8_t{0});
        }
        regs_[a] = static_cast<std::uint8_t>(v & ~(reg::user_ctrl::FIFO_RESET |
                                                   reg::user_ctrl::I2C_MST_RESET |
                                                   reg::user_ctrl::SIG_COND_RESET));
        return;
    }
    case R(Reg::SMPLRT_DIV):
    case R(Reg::CONFIG):
        regs_[a] = v;
        rebase();
        return;
    default: regs_[a] = v; return;
    }
}

I2cStatus Model::write(std::uint8_t address, const std::uint8_t* tx, std::size_t n) {
    if (!present_ || address != options_.address || n == 0) {
        return Err{I2cError::AddressNack};
    }
    update();
    pointer_ = tx[0] & 0x7Fu;
    for (std::size_t i = 1; i < n; ++i) {
        write_register(pointer_, tx[i]);
        if (pointer_ != R(Reg::FIFO_R_W)) {
            pointer_ = static_cast<std::uint8_t>((pointer_ + 1) & 0x7Fu);
        }
    }
    return {};
}

I2cStatus Model::write_read(std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                            std::uint8_t* rx, std::size_t nrx) {
    const I2cStatus w = write(address, tx, ntx);
    if (!w.ok()) {
        return w;
    }
    for (std::size_t i = 0; i < nrx; ++i) {
        rx[i] = read_register(pointer_);
        if (pointer_ != R(Reg::FIFO_R_W)) {
            pointer_ = static_cast<std::uint8_t>((pointer_ + 1) & 0x7Fu);
        }
    }
    return {};
}

void Model::drop_fifo_bytes(std::size_t n) {
    fifo_.erase(fifo_.begin(),
                fifo_.begin() + static_cast<std::ptrdiff_t>(std::min(n, fifo_.size())));
}

void Model::corrupt_fifo_byte(std::size_t index, std::uint8_t mask) {
    if (index < fifo_.size()) {
        fifo_[index] = static_cast<std::uint8_t>(fifo_[index] ^ mask);
    }
}

} // namespace mpu6050::sim
