#include "hal/host/replay_bus.hpp"

#include <cstring>

namespace hal::host {

namespace {

std::string describe_call(TraceOp op, std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                          std::size_t nrx) {
    TraceRecord r;
    r.op = op;
    r.address = address;
    r.tx.assign(tx, tx + ntx);
    std::string text = format_record(r, false);
    // format_record ends in "<rx> ok"; replace that tail by the read length.
    if (const std::size_t tail = text.rfind(" - ok"); tail != std::string::npos) {
        text.erase(tail);
    }
    if (op == TraceOp::WriteRead || op == TraceOp::Read) {
        text += " (read " + std::to_string(nrx) + ")";
    }
    return text;
}

} // namespace

ReplayBus::ReplayBus(std::vector<TraceRecord> records, std::string name)
    : owned_{std::move(records)}, records_{&owned_}, name_{std::move(name)} {}

ReplayBus::ReplayBus(Borrow, const std::vector<TraceRecord>& records, std::string name)
    : records_{&records}, name_{std::move(name)} {}

I2cStatus ReplayBus::write(std::uint8_t address, const std::uint8_t* tx, std::size_t n) {
    return replay(TraceOp::Write, address, tx, n, nullptr, 0);
}

I2cStatus ReplayBus::write_read(std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                                std::uint8_t* rx, std::size_t nrx) {
    return replay(TraceOp::WriteRead, address, tx, ntx, rx, nrx);
}

I2cStatus ReplayBus::recover() {
    return replay(TraceOp::Recover, 0, nullptr, 0, nullptr, 0);
}

I2cStatus ReplayBus::replay(TraceOp op, std::uint8_t address, const std::uint8_t* tx,
                            std::size_t ntx, std::uint8_t* rx, std::size_t nrx) {
    if (rx != nullptr && nrx > 0) {
        std::memset(rx, POISON, nrx);
    }
    if (mismatch_) {
        return Err{I2cError::BusBusy};
    }
    // The call is described only for a message: formatting it on every call would cost more
    // than the rest of the replay.
    const std::vector<TraceRecord>& records = *records_;
    if (next_ >= records.size()) {
        const std::string actual = describe_call(op, address, tx, ntx, nrx);
        const long last = records.empty() ? 0 : records.back().line;
        mismatch_ = name_ + ":" + std::to_string(last) +
                    ": expected no more transactions after the last record, got `" + actual + "`";
        return Err{I2cError::BusBusy};
    }
    const TraceRecord& expected = records[next_];
    bool same = expected.op == op && expected.status.kind != TraceStatus::Kind::Malformed &&
                (op == TraceOp::Recover || expected.address == address) &&
                expected.tx.size() == ntx &&
                (ntx == 0 || std::memcmp(expected.tx.data(), tx, ntx) == 0);
    // A successful read must deliver exactly the recorded number of bytes; a failed one may have
    // recorded none.
    if (same && (op == TraceOp::WriteRead || op == TraceOp::Read) &&
        (expected.status.is_ok() || !expected.rx.empty())) {
        same = expected.rx.size() == nrx;
    }
    if (!same) {
        const std::string wanted = format_record(expected, false);
        mismatch_ = name_ + ":" + std::to_string(expected.line) + ": expected `" + wanted +
                    "`, got `" + describe_call(op, address, tx, ntx, nrx) + "`";
        return Err{I2cError::BusBusy};
    }
    if (clock_ != nullptr) {
        if (next_ == 0) {
            first_now_us_ = clock_->now_us();
        }
        const std::uint64_t due = expected.t_us - records.front().t_us;
        const std::uint64_t at = clock_->now_us() - first_now_us_;
        if (at + tolerance_us_ < due) {
            mismatch_ = name_ + ":" + std::to_string(expected.line) + ": expected `" +
                        format_record(expected, false) + "` at +" + std::to_string(due) +
                        " us, got it at +" + std::to_string(at) + " us (too early)";
            return Err{I2cError::BusBusy};
        }
    }
    ++next_;
    if (!expected.status.is_ok()) {
        return Err{expected.status.error};
    }
    if (rx != nullptr && nrx > 0) { // as the poisoning above: a null rx receives nothing
        std::memcpy(rx, expected.rx.data(), nrx);
    }
    return {};
}

} // namespace hal::host
