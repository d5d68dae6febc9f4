#pragma once
// Recorder bus: wraps any bus and logs every transaction (time, address, bytes, status) as
// trace records, so a trace can be captured wherever the driver runs. host_sim's trace writer
// turns the records into the text format of docs/trace-format.md.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/clock.hpp"
#include "hal/host/trace_record.hpp"
#include "hal/i2c.hpp"

namespace hal::host {

template <class Bus, class Clock> class RecorderBus {
    static_assert(is_i2c_bus_v<Bus>, "RecorderBus wraps an I2C bus (hal/i2c.hpp)");
    static_assert(is_clock_v<Clock>, "RecorderBus needs a clock (hal/clock.hpp)");

  public:
    RecorderBus(Bus& inner, Clock& clock) : inner_{inner}, clock_{clock} {}

    I2cStatus write(std::uint8_t address, const std::uint8_t* tx, std::size_t n) {
        TraceRecord r = start(TraceOp::Write, address, tx, n);
        const I2cStatus s = inner_.write(address, tx, n);
        finish(r, s, nullptr, 0);
        return s;
    }

    I2cStatus write_read(std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                         std::uint8_t* rx, std::size_t nrx) {
        TraceRecord r = start(TraceOp::WriteRead, address, tx, ntx);
        const I2cStatus s = inner_.write_read(address, tx, ntx, rx, nrx);
        finish(r, s, rx, nrx);
        return s;
    }

    I2cStatus recover() {
        TraceRecord r = start(TraceOp::Recover, 0, nullptr, 0);
        const I2cStatus s = inner_.recover();
        finish(r, s, nullptr, 0);
        return s;
    }

    [[nodiscard]] const std::vector<TraceRecord>& records() const { return records_; }
    /// Moves the records out (the recorder starts empty again).
    std::vector<TraceRecord> take() { return std::move(records_); }

  private:
    TraceRecord start(TraceOp op, std::uint8_t address, const std::uint8_t* tx, std::size_t n) {
        TraceRecord r;
        r.t_us = clock_.now_us();
        r.address = address;
        r.op = op;
        if (n > 0) {
            r.tx.assign(tx, tx + n);
        }
        return r;
    }

    void finish(TraceRecord& r, const I2cStatus& s, const std::uint8_t* rx, std::size_t nrx) {
        r.status = s.ok() ? TraceStatus::ok() : TraceStatus::failed(s.error());
        if (s.ok() && nrx > 0) {
            r.rx.assign(rx, rx + nrx);
        }
        records_.push_back(std::move(r));
    }

    Bus& inner_;
    Clock& clock_;
    std::vector<TraceRecord> records_;
};

} // namespace hal::host
