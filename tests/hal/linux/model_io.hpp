#pragma once
// The i2c-dev seam (hal/linux/i2c_dev.hpp, I2cDevIo) answered by the MPU-6050 register model
// instead of the kernel: each I2C_RDWR is checked to have the shape the kernel takes (one write
// message, or a write and an I2C_M_RD read to the same address), handed to the model, and takes
// its time on the bus at 400 kHz on the simulated clock. Faults are errnos scheduled by transfer
// number, returned as the kernel returns them (-1, errno set) without touching the model.
#include <linux/i2c-dev.h>
#include <linux/i2c.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "drivers/mpu6050/sim/model.hpp"
#include "hal/host/sim_clock.hpp"
#include "hal/linux/i2c_dev.hpp"

namespace test_support {

class ModelIo final : public hal::linux_os::I2cDevIo {
  public:
    /// One message as the bus passed it.
    struct Message {
        std::uint16_t addr;
        std::uint16_t flags;
        std::vector<std::uint8_t> bytes; ///< written bytes; for a read, its length in zeros
    };

    ModelIo(mpu6050::sim::Model& model, hal::host::SimClock& clock)
        : model_{model}, clock_{clock} {}

    /// Transfer `index` (0-based, in call order) fails with `error`.
    void fail_at(std::size_t index, int error) { faults_[index] = error; }
    /// Called before every transfer with its index (e.g. to raise a signal).
    std::function<void(std::size_t)> before;

    int rdwr(i2c_rdwr_ioctl_data& data) override {
        const std::size_t index = calls_.size();
        if (before) {
            before(index);
        }
        std::vector<Message> call;
        std::size_t bits = 2; // START and STOP
        for (std::uint32_t i = 0; i < data.nmsgs; ++i) {
            const i2c_msg& m = data.msgs[i];
            const bool read = (m.flags & I2C_M_RD) != 0;
            call.push_back(Message{m.addr, m.flags,
                                   read ? std::vector<std::uint8_t>(m.len)
                                        : std::vector<std::uint8_t>(m.buf, m.buf + m.len)});
            bits += 9U * (1U + m.len); // address byte and data bytes, each with its ACK bit
        }
        calls_.push_back(call);
        clock_.advance_us(bits * 10U / 4U); // 2.5 us a bit at 400 kHz
        if (const auto f = faults_.find(index); f != faults_.end()) {
            errno = f->second;
            return -1;
        }
        hal::I2cStatus s;
        const i2c_msg* m = data.msgs;
        if (data.nmsgs == 1 && (m[0].flags & I2C_M_RD) == 0) {
            s = model_.write(static_cast<std::uint8_t>(m[0].addr), m[0].buf, m[0].len);
        } else if (data.nmsgs == 2 && m[0].flags == 0 && m[1].flags == I2C_M_RD &&
                   m[0].addr == m[1].addr) {
            s = model_.write_read(static_cast<std::uint8_t>(m[0].addr), m[0].buf, m[0].len,
                                  m[1].buf, m[1].len);
        } else {
            errno = EOPNOTSUPP; // a shape this bus never sends
            return -1;
        }
        if (!s.ok()) {
            // As i2c-bcm2835 reports a NACK (the model's only failure: an absent device).
            errno = EREMOTEIO;
            return -1;
        }
        return static_cast<int>(data.nmsgs);
    }

    /// Every transfer so far, its messages as passed.
    [[nodiscard]] const std::vector<std::vector<Message>>& calls() const { return calls_; }

  private:
    mpu6050::sim::Model& model_;
    hal::host::SimClock& clock_;
    std::map<std::size_t, int> faults_;
    std::vector<std::vector<Message>> calls_;
};

} // namespace test_support
