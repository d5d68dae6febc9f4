#pragma once
// Strict replay bus: the code under test must issue exactly the recorded transactions, in order.
// Each call is compared with the next record (operation, address, bytes written, number of bytes
// to read); a match returns the recorded status and bytes. The first mismatch is kept as a
// message `name:line: expected <recorded>, got <actual>` and every later call fails with
// BusBusy, so a test sees both the message and the driver's reaction.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hal/host/sim_clock.hpp"
#include "hal/host/trace_record.hpp"
#include "hal/i2c.hpp"

namespace hal::host {

class ReplayBus {
  public:
    ReplayBus(const ReplayBus&) = delete; // records_ may point into owned_
    ReplayBus& operator=(const ReplayBus&) = delete;
    /// `name` prefixes messages (usually the trace file path).
    explicit ReplayBus(std::vector<TraceRecord> records, std::string name = "trace");
    /// Replays `records` without copying them; they must outlive the bus.
    struct Borrow {};
    ReplayBus(Borrow, const std::vector<TraceRecord>& records, std::string name = "trace");

    I2cStatus write(std::uint8_t address, const std::uint8_t* tx, std::size_t n);
    I2cStatus write_read(std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                         std::uint8_t* rx, std::size_t nrx);
    I2cStatus recover();

    /// Also requires each transaction to come no earlier than recorded (relative to the first
    /// one, minus `tolerance_us`): the waits of the recorded sequence are kept.
    void check_timing(const SimClock& clock, std::uint64_t tolerance_us = 0) {
        clock_ = &clock;
        tolerance_us_ = tolerance_us;
    }

    /// The first mismatch, if any.
    [[nodiscard]] const std::optional<std::string>& mismatch() const { return mismatch_; }
    /// Records consumed so far.
    [[nodiscard]] std::size_t position() const { return next_; }
    [[nodiscard]] std::size_t remaining() const { return records_->size() - next_; }
    /// True when every record was replayed and nothing mismatched.
    [[nodiscard]] bool finished_cleanly() const { return !mismatch_ && remaining() == 0; }

    /// Byte written into rx for a recorded failure (so a caller that uses it anyway is caught).
    static constexpr std::uint8_t POISON = 0xEE;

  private:
    I2cStatus replay(TraceOp op, std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                     std::uint8_t* rx, std::size_t nrx);

    std::vector<TraceRecord> owned_;
    const std::vector<TraceRecord>* records_; ///< &owned_, or the borrowed records
    std::string name_;
    std::size_t next_ = 0;
    std::optional<std::string> mismatch_;
    const SimClock* clock_ = nullptr;
    std::uint64_t tolerance_us_ = 0;
    std::uint64_t first_now_us_ = 0;
};

static_assert(is_i2c_bus_v<ReplayBus>);

} // namespace hal::host
