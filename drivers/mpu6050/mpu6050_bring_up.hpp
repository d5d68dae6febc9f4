#pragma once
// Mpu6050::step(): the bring-up state machine of bring_up.hpp, one bus transaction per step.
#include "drivers/mpu6050/mpu6050.hpp"

namespace mpu6050 {

template <class Bus, class Clock> BringUpStep Mpu6050<Bus, Clock>::step() {
    switch (state_) {
    case BringUpState::Idle:
    case BringUpState::Failed: start_bring_up(); return pending(BringUpState::Probe, 0);
    case BringUpState::Ready:
        return BringUpStep{BringUpStep::Kind::Done, 0, Error{ErrorCode::NotReady}};

    case BringUpState::Probe: {
        const auto p = probe_once();
        if (p.ok()) {
            return pending(BringUpState::Reset, 0);
        }
        if (health_.fatal || ++attempt_ >= config().probe_attempts) {
            return failed(p.error());
        }
        return pending(BringUpState::Probe, config().timing.probe_retry_us);
    }
    case BringUpState::Reset:
        if (const Status s = io_.write(Reg::PWR_MGMT_1, pwr_mgmt_1::DEVICE_RESET); !s.ok()) {
            return failed(s);
        }
        reset_started_us_ = clock_.now_us();
        return pending(BringUpState::WaitReset, config().timing.reset_wait_us);
    case BringUpState::WaitReset: {
        // A device in reset may not answer: a failed poll is counted and polled again until the
        // limit; only a good read of exactly 0x40 (asleep, reset done) ends the wait.
        const auto v = io_.read(Reg::PWR_MGMT_1);
        if (health_.fatal) {
            return failed(v.error());
        }
        if (v.ok() && v.value() == kPwrMgmt1ResetValue) {
            return pending(BringUpState::PathReset, 0);
        }
        if (clock_.now_us() - reset_started_us_ >= config().timing.reset_limit_us) {
            return failed(Error{ErrorCode::ResetTimeout, hal::I2cError::AddressNack,
                                addr(Reg::PWR_MGMT_1), v.ok() ? v.value() : std::uint8_t{0}});
        }
        return pending(BringUpState::WaitReset, config().timing.reset_poll_us);
    }
    case BringUpState::PathReset: {
        const auto all = static_cast<std::uint8_t>(signal_path_reset::GYRO_RESET |
                                                   signal_path_reset::ACCEL_RESET |
                                                   signal_path_reset::TEMP_RESET);
        if (const Status s = io_.write(Reg::SIGNAL_PATH_RESET, all); !s.ok()) {
            return failed(s);
        }
        index_ = 0;
        return pending(BringUpState::Configure, config().timing.path_reset_wait_us);
    }
    case BringUpState::Configure: {
        // The table's entries in order, but for the FIFO's (the Fifo step writes those):
        // PWR_MGMT_1 (awake, then the wake wait), PWR_MGMT_2, then CONFIG .. INT_ENABLE.
        const RegisterSetting& e = table_[index_];
        if (const Status s = io_.write(e.reg, e.set); !s.ok()) {
            return failed(s);
        }
        const std::uint32_t wait = e.reg == Reg::PWR_MGMT_1 ? config().timing.wake_wait_us : 0;
        if (++index_ < kRegisterTableSize && !written_by_fifo_reset(table_[index_].reg)) {
            return pending(BringUpState::Configure, wait);
        }
        index_ = 0;
        return pending(have_offsets_ ? BringUpState::Offsets : BringUpState::Fifo, 0);
    }
    case BringUpState::Offsets:
        if (const Status s = write_offsets(); !s.ok()) {
            return failed(s);
        }
        index_ = 0;
        return pending(BringUpState::Fifo, 0);
    case BringUpState::Fifo: {
        if (!config().fifo) {
            index_ = 0;
            return pending(BringUpState::Verify, 0);
        }
        // The one FIFO reset sequence (config.hpp), one write per step.
        const auto sequence = fifo_reset_sequence(table_, config().timing.fifo_reset_wait_us);
        const RegisterWrite& w = sequence[index_];
        if (const Status s = io_.write(w.reg, w.value); !s.ok()) {
            return failed(s);
        }
        if (++index_ < sequence.size()) {
            return pending(BringUpState::Fifo, w.wait_us);
        }
        ++health_.fifo_resets;
        index_ = 0;
        return pending(BringUpState::Verify, 0);
    }
    case BringUpState::Verify: {
        const RegisterSetting& e = table_[index_];
        const auto v = io_.read(e.reg);
        if (!v.ok()) {
            return failed(v.error());
        }
        if (!e.matches(v.value())) {
            ++health_.bad_registers;
            return failed(Error{ErrorCode::ConfigMismatch, hal::I2cError::AddressNack, addr(e.reg),
                                v.value()});
        }
        if (++index_ < kRegisterTableSize) {
            return pending(BringUpState::Verify, 0);
        }
        return pending(have_offsets_ ? BringUpState::VerifyOffsets : BringUpState::Discard,
                       have_offsets_ ? 0 : sample_period_us());
    }
    case BringUpState::VerifyOffsets:
        if (const Status s = verify_offsets(); !s.ok()) {
            return failed(s);
        }
        return pending(BringUpState::Discard, sample_period_us());
    case BringUpState::Discard: {
        // The first sample after wake is not trusted (docs/mpu6050.md, "Initialisation
        // sequence"): read and drop it.
        std::uint8_t block[kSampleBlockBytes];
        if (const Status s = io_.read(Reg::ACCEL_XOUT_H, block, kSampleBlockBytes); !s.ok()) {
            return failed(s);
        }
        state_ = BringUpState::Ready;
        ever_ready_ = true;
        health_.consecutive_failures = 0;
        reads_since_check_ = 0;
        io_.clear_recovered();
        return BringUpStep{BringUpStep::Kind::Done, 0, Error{ErrorCode::NotReady}};
    }
    }
    return failed(Error{ErrorCode::NotReady});
}

} // namespace mpu6050
