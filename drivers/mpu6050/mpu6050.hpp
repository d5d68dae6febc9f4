#pragma once
// MPU-6050 driver: a template over the bus and clock types, holding both by reference (static
// polymorphism; hal/i2c.hpp and hal/clock.hpp state what they must offer). Freestanding: no heap,
// no exceptions; every wait bounded; every failure an Error value.
//
// Guarantees: a failed or implausible read never yields a sample (the Result holds an error and
// no sample); errors are counted in health(); after `reinit_after_failures` failed reads in a
// row, a found silent reset, a configuration mismatch or a recovered stuck bus, the next read
// re-initialises the sensor (whole bring-up, `boot_attempts` tries).
// The class and its sample path are here; the bring-up state machine, the FIFO reader, the
// self-test and the calibration are member functions defined in mpu6050_*.hpp.
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "drivers/mpu6050/bring_up.hpp"
#include "drivers/mpu6050/calibration.hpp"
#include "drivers/mpu6050/config.hpp"
#include "drivers/mpu6050/errors.hpp"
#include "drivers/mpu6050/family.hpp"
#include "drivers/mpu6050/fifo.hpp"
#include "drivers/mpu6050/health.hpp"
#include "drivers/mpu6050/register_io.hpp"
#include "drivers/mpu6050/sample.hpp"
#include "drivers/mpu6050/self_test.hpp"
#include "hal/clock.hpp"

namespace mpu6050 {

struct DeviceInfo {
    std::uint8_t who_am_i = 0;
    Part part = Part::Unknown;
    Family family = Family::Unknown;
};

/// Die temperature limits for plausibility, as raw MPU-6050 codes: -40..+85 degC operating range
/// (PS §6.3), raw = (T - 36.53) * 340 (RM §4.18).
inline constexpr std::int16_t kTempRawMin = -26020;
inline constexpr std::int16_t kTempRawMax = 16480;

template <class Bus, class Clock> class Mpu6050 {
    static_assert(hal::is_i2c_bus_v<Bus>, "Bus must satisfy hal::is_i2c_bus (hal/i2c.hpp)");
    static_assert(hal::is_clock_v<Clock>, "Clock must satisfy hal::is_clock (hal/clock.hpp)");

  public:
    /// The driver over `bus` and `clock` (both held by reference), set up as `config` says
    /// (its register table made here, once).
    Mpu6050(Bus& bus, Clock& clock, const Config& config = {})
        : io_{bus, config.address, health_}, clock_{clock}, config_{config},
          table_{make_register_table(config)} {}

    // --- bring-up -------------------------------------------------------------------------
    /// Blocking bring-up: runs the state machine to the end, up to `boot_attempts` times.
    Status init() {
        if (!is_valid(config())) {
            return fail(ErrorCode::InvalidConfig);
        }
        Error last{ErrorCode::NotReady};
        for (std::uint8_t attempt = 0; attempt < config().boot_attempts; ++attempt) {
            start_bring_up();
            const std::uint32_t limit =
                max_bring_up_steps(config().probe_attempts, config().timing);
            BringUpStep s{BringUpStep::Kind::Pending, 0, last};
            for (std::uint32_t i = 0; i < limit && s.kind == BringUpStep::Kind::Pending; ++i) {
                s = step();
                if (s.kind == BringUpStep::Kind::Pending && s.wait_us > 0) {
                    clock_.delay_us(s.wait_us);
                }
            }
            if (s.kind == BringUpStep::Kind::Done) {
                return {};
            }
            last = s.kind == BringUpStep::Kind::Failed ? s.error : Error{ErrorCode::NotReady};
            if (health_.fatal) {
                break;
            }
        }
        state_ = BringUpState::Failed;
        return hal::Err<Error>{last};
    }

    /// Starts a non-blocking bring-up; drive it with step().
    void start_bring_up() {
        state_ = BringUpState::Probe;
        attempt_ = 0;
        index_ = 0;
        io_.clear_recovered();
    }

    /// One step of the bring-up state machine (at most one bus transaction).
    BringUpStep step();

    /// WHO_AM_I once: classifies the value (the caller retries; bring-up does).
    Result<DeviceInfo> probe_once() {
        const auto who = io_.read(Reg::WHO_AM_I);
        if (!who.ok()) {
            return hal::Err<Error>{who.error()};
        }
        const Part part = classify(who.value());
        device_ = DeviceInfo{who.value(), part, family_of(part)};
        if (part == Part::Unknown) {
            return fail(ErrorCode::UnknownDevice, addr(Reg::WHO_AM_I), who.value());
        }
        if (!config().accept.contains(part)) {
            return fail(ErrorCode::RejectedDevice, addr(Reg::WHO_AM_I), who.value());
        }
        return device_;
    }

    // --- samples --------------------------------------------------------------------------
    /// One 14-byte burst from ACCEL_XOUT_H, decoded, checked and remapped; re-initialises first
    /// when a fault asked for it, and re-checks one table entry every `check_every_reads`.
    Result<Sample> read() {
        if (const Status s = service(); !s.ok()) {
            return hal::Err<Error>{s.error()};
        }
        if (++reads_since_check_ >= config().check_every_reads) {
            reads_since_check_ = 0;
            if (const Status c = check_next(); !c.ok()) {
                return failed_read(c.error());
            }
        }
        const auto chip = read_chip();
        if (!chip.ok()) {
            return hal::Err<Error>{chip.error()};
        }
        return deliver(chip.value());
    }

    /// Like read(), but only when the chip has a sample the caller has not seen: checks
    /// INT_STATUS.DATA_RDY_INT first (needs `interrupt.data_ready`; the read clears it), so
    /// polling faster than the sample rate never returns the same sample twice.
    Result<Sample> read_new() {
        if (!config().interrupt.data_ready) {
            return fail(ErrorCode::InvalidConfig, addr(Reg::INT_ENABLE));
        }
        if (const Status s = service(); !s.ok()) {
            return hal::Err<Error>{s.error()};
        }
        const auto ready = data_ready();
        if (!ready.ok()) {
            return failed_read(ready.error());
        }
        if (!ready.value()) {
            return fail(ErrorCode::NoNewSample, addr(Reg::INT_STATUS));
        }
        return read();
    }

    /// DATA_RDY_INT from INT_STATUS (reading it clears the latched interrupt).
    Result<bool> data_ready() {
        const auto status = io_.read(Reg::INT_STATUS);
        if (!status.ok()) {
            return hal::Err<Error>{status.error()};
        }
        return (status.value() & int_status::DATA_RDY_INT) != 0;
    }

    // --- health and re-initialisation -----------------------------------------------------
    /// Re-initialises when needed; returns NotReady/BusStuck while the device is unusable.
    Status service() {
        if (health_.fatal) {
            return fail(ErrorCode::BusStuck);
        }
        if (io_.recovered_since_init() && state_ == BringUpState::Ready) {
            state_ = BringUpState::Failed; // the sensor may have lost a transfer half-way
        }
        if (state_ == BringUpState::Ready) {
            return {};
        }
        if (ever_ready_) {
            ++health_.reinits;
        }
        return init();
    }

    /// Reads the table's entry for `reg` back; a mismatch marks the device for
    /// re-initialisation.
    Status check_register(Reg reg) { return check(entry(table_, reg)); }

    /// Re-checks the next table entry (round robin): finds a silent sensor reset.
    Status check_next() { return check(table_[check_index_++ % kRegisterTableSize]); }

    /// Gyro user offsets (XG/YG/ZG_OFFS_USR, +-1000 dps LSB). Kept and re-written after every
    /// reset; written and read back now when the device is up. When that fails the previous
    /// offsets are kept (and written again at the next re-initialisation).
    Status set_gyro_offsets(const std::int16_t (&offsets)[3]) {
        std::int16_t previous[3];
        const bool had = have_offsets_;
        for (unsigned i = 0; i < 3; ++i) {
            previous[i] = offsets_[i];
            offsets_[i] = offsets[i];
        }
        have_offsets_ = true;
        if (state_ != BringUpState::Ready) {
            return {};
        }
        Status s = write_offsets();
        if (s.ok()) {
            s = verify_offsets();
        }
        if (!s.ok()) {
            for (unsigned i = 0; i < 3; ++i) {
                offsets_[i] = previous[i];
            }
            have_offsets_ = had;
        }
        return s;
    }
    /// The accelerometer offset registers (+-16 g LSB, 2048 per g, bit 0 the part's own): at
    /// 0x06/0x08/0x0A on the MPU-6050, 0x77/0x7A/0x7D on the 6500 class. The part loads its
    /// factory values into them at every reset; the driver does not keep or rewrite them (the
    /// caller does: firmware/app/calibration_control.hpp). A part of unknown family is refused
    /// (Unsupported), a device not up is NotReady.
    Status read_accel_offsets(std::int16_t (&out)[3]) {
        if (const Status s = accel_offsets_known(); !s.ok()) {
            return s;
        }
        for (unsigned i = 0; i < 3; ++i) {
            std::uint8_t b[2];
            if (const Status s = io_.read(accel_offset_reg(i), b, 2); !s.ok()) {
                return s;
            }
            out[i] = be16(b[0], b[1]);
        }
        return {};
    }
    /// Writes the three registers and reads them back (ConfigMismatch names the first that
    /// differs).
    Status write_accel_offsets(const std::int16_t (&values)[3]) {
        if (const Status s = accel_offsets_known(); !s.ok()) {
            return s;
        }
        for (unsigned i = 0; i < 3; ++i) {
            const auto u = static_cast<std::uint16_t>(values[i]);
            const std::uint8_t b[2] = {static_cast<std::uint8_t>(u >> 8),
                                       static_cast<std::uint8_t>(u & 0xFFu)};
            if (const Status s = io_.write_burst(accel_offset_reg(i), b, 2); !s.ok()) {
                return s;
            }
        }
        std::int16_t back[3];
        if (const Status s = read_accel_offsets(back); !s.ok()) {
            return s;
        }
        for (unsigned i = 0; i < 3; ++i) {
            if (back[i] != values[i]) {
                ++health_.bad_registers;
                return fail(ErrorCode::ConfigMismatch, addr(accel_offset_reg(i)),
                            static_cast<std::uint8_t>(static_cast<std::uint16_t>(back[i]) >> 8));
            }
        }
        return {};
    }
    [[nodiscard]] bool has_gyro_offsets() const { return have_offsets_; }
    [[nodiscard]] const std::int16_t (&gyro_offsets() const)[3] { return offsets_; }

    // --- FIFO, self-test, calibration (fifo.hpp, self_test.hpp, calibration.hpp) -----------
    /// FIFO mode (Config::fifo): reads up to `max` whole packets into `out`; returns how many
    /// were delivered (0 when the FIFO holds less than one packet).
    Result<std::size_t> read_fifo(Sample* out, std::size_t max);
    /// The FIFO reset sequence (fifo_reset_sequence()), run now with its waits.
    Status reset_fifo();
    /// The factory-trim self-test on a ready MPU-6050-family device; `samples` readings are
    /// averaged for each phase. The configuration is restored and verified afterwards.
    Result<SelfTestReport> self_test(std::uint16_t samples = 50);
    /// Which frame measure_still() gathers in: the chip's (for its offset registers) or the
    /// board's (after the remap: the frame of the delivered samples and of the calibration).
    enum class Axes : std::uint8_t { Chip, Board };
    /// `options.samples` reads at the sample period, checked for stillness (calibration.hpp);
    /// Moving, with the reason in the error's value, when the sensor was not still.
    Result<StillWindow> measure_still(const CalibrationOptions& options, Axes axes);
    /// Gyro bias at rest into the gyro offset registers; refuses, with the reason, when moving.
    Result<GyroCalibration> calibrate_gyro_bias(const CalibrationOptions& options = {});

    // --- state ------------------------------------------------------------------------------
    [[nodiscard]] const Health& health() const { return health_; }
    [[nodiscard]] const DeviceInfo& device() const { return device_; }
    [[nodiscard]] const Config& config() const { return config_; }
    [[nodiscard]] const RegisterTable& table() const { return table_; }
    [[nodiscard]] BringUpState state() const { return state_; }
    [[nodiscard]] bool ready() const { return state_ == BringUpState::Ready; }
    /// Microseconds between samples at the achieved rate.
    [[nodiscard]] std::uint32_t sample_period_us() const {
        const std::uint8_t dlpf = effective_dlpf(config());
        return static_cast<std::uint32_t>((1'000'000U / gyro_output_rate_hz(dlpf)) *
                                          (1U + smplrt_div_for(config().sample_rate_hz, dlpf)));
    }

  private:
    /// One checked 14-byte burst in the chip frame (no remap), counted like read(); for the
    /// calibration and self-test, which work on chip axes. Needs a ready device.
    Result<RawSample> read_chip() {
        std::uint8_t block[kSampleBlockBytes];
        if (const Status s = io_.read(Reg::ACCEL_XOUT_H, block, kSampleBlockBytes); !s.ok()) {
            return hal::Err<Error>{note_failure(s.error())};
        }
        const auto checked = check_block(block);
        if (!checked.ok()) {
            return hal::Err<Error>{note_failure(checked.error())};
        }
        health_.consecutive_failures = 0;
        ++health_.samples;
        return checked.value();
    }

    /// Turns a raw chip-frame sample into a delivered one (remap, ranges, time stamp).
    [[nodiscard]] Sample deliver(const RawSample& chip) const {
        const RawSample board = config().remap.apply(chip);
        return Sample{board, clock_.now_us(), config().accel_range, config().gyro_range,
                      device_.family == Family::Mpu6500};
    }

    /// Decodes a sample block and applies the plausibility checks (counted in health()).
    Result<RawSample> check_block(const std::uint8_t (&block)[kSampleBlockBytes]) {
        bool all_zero = true;
        bool all_ones = true;
        for (const std::uint8_t b : block) {
            all_zero = all_zero && b == 0x00;
            all_ones = all_ones && b == 0xFF;
        }
        if (all_zero || all_ones) {
            ++health_.no_data;
            // Registers at reset value look like this: check for a silent reset right away.
            if (const Status c = check_register(Reg::PWR_MGMT_1); !c.ok()) {
                return hal::Err<Error>{c.error()};
            }
            return fail(ErrorCode::NoData, addr(Reg::ACCEL_XOUT_H), block[0]);
        }
        const RawSample s = decode_sample(block);
        if (device_.family != Family::Mpu6500 && (s.temp < kTempRawMin || s.temp > kTempRawMax)) {
            ++health_.implausible;
            return fail(ErrorCode::Implausible, addr(Reg::TEMP_OUT_H), block[6]);
        }
        return s;
    }

    /// Reads a table entry back (check_register, check_next).
    Status check(const RegisterSetting& e) {
        const auto v = io_.read(e.reg);
        if (!v.ok()) {
            return hal::Err<Error>{v.error()};
        }
        if (e.matches(v.value())) {
            return {};
        }
        state_ = BringUpState::Failed;
        if (e.reg == Reg::PWR_MGMT_1 && (v.value() & pwr_mgmt_1::SLEEP) != 0) {
            ++health_.silent_resets;
            return fail(ErrorCode::SilentReset, addr(e.reg), v.value());
        }
        ++health_.bad_registers;
        return fail(ErrorCode::ConfigMismatch, addr(e.reg), v.value());
    }

    /// Counts a failed read; after `reinit_after_failures` in a row the device is re-initialised.
    Error note_failure(const Error& e) {
        if (++health_.consecutive_failures >= config().reinit_after_failures) {
            health_.consecutive_failures = 0;
            state_ = BringUpState::Failed;
        }
        return e;
    }
    Result<Sample> failed_read(const Error& e) { return hal::Err<Error>{note_failure(e)}; }

    // FIFO and self-test steps (fifo.hpp, self_test.hpp).
    Result<std::size_t> fifo_fault(ErrorCode code, std::uint8_t reg, std::uint8_t value,
                                   Sample* out, std::size_t n);
    Result<bool> self_test_average(std::uint16_t n, float (&accel)[3], float (&gyro)[3]);
    Status write_self_test_registers(const std::uint8_t (&values)[4]);

    /// The accelerometer offset register of axis i on this part's family.
    [[nodiscard]] Reg accel_offset_reg(unsigned i) const {
        constexpr Reg k6050[3] = {Reg::XA_OFFS_H, Reg::YA_OFFS_H, Reg::ZA_OFFS_H};
        constexpr Reg k6500[3] = {Reg::XA_OFFSET_H_6500, Reg::YA_OFFSET_H_6500,
                                  Reg::ZA_OFFSET_H_6500};
        return device_.family == Family::Mpu6500 ? k6500[i % 3U] : k6050[i % 3U];
    }
    Status accel_offsets_known() {
        if (state_ != BringUpState::Ready) {
            return fail(ErrorCode::NotReady);
        }
        if (device_.family == Family::Unknown) {
            return fail(ErrorCode::Unsupported, addr(Reg::WHO_AM_I), device_.who_am_i);
        }
        return {};
    }

    Status write_offsets() {
        std::uint8_t bytes[6];
        for (std::size_t i = 0; i < 3; ++i) {
            const auto u = static_cast<std::uint16_t>(offsets_[i]);
            bytes[2 * i] = static_cast<std::uint8_t>(u >> 8);
            bytes[2 * i + 1] = static_cast<std::uint8_t>(u & 0xFFu);
        }
        return io_.write_burst(Reg::XG_OFFS_USRH, bytes, 6);
    }
    Status verify_offsets() {
        std::uint8_t bytes[6];
        if (const Status s = io_.read(Reg::XG_OFFS_USRH, bytes, 6); !s.ok()) {
            return s;
        }
        for (std::size_t i = 0; i < 3; ++i) {
            if (be16(bytes[2 * i], bytes[2 * i + 1]) != offsets_[i]) {
                ++health_.bad_registers;
                return fail(ErrorCode::ConfigMismatch,
                            static_cast<std::uint8_t>(addr(Reg::XG_OFFS_USRH) + 2 * i),
                            bytes[2 * i]);
            }
        }
        return {};
    }

    BringUpStep pending(BringUpState next, std::uint32_t wait_us) {
        state_ = next;
        return BringUpStep{BringUpStep::Kind::Pending, wait_us, Error{ErrorCode::NotReady}};
    }
    BringUpStep failed(const Error& e) {
        state_ = BringUpState::Failed;
        return BringUpStep{BringUpStep::Kind::Failed, 0, e};
    }
    BringUpStep failed(const Status& s) { return failed(s.error()); }

    RegisterIo<Bus> io_;
    Clock& clock_;
    Config config_;
    RegisterTable table_;
    Health health_{};
    DeviceInfo device_{};
    BringUpState state_ = BringUpState::Idle;
    bool ever_ready_ = false;
    std::uint8_t attempt_ = 0;
    std::size_t index_ = 0;
    std::uint64_t reset_started_us_ = 0;
    std::size_t check_index_ = 0;
    std::uint16_t reads_since_check_ = 0;
    std::int16_t offsets_[3] = {0, 0, 0};
    bool have_offsets_ = false;
};

} // namespace mpu6050

#include "drivers/mpu6050/mpu6050_bring_up.hpp"
#include "drivers/mpu6050/mpu6050_calibration.hpp"
#include "drivers/mpu6050/mpu6050_fifo.hpp"
#include "drivers/mpu6050/mpu6050_self_test.hpp"
