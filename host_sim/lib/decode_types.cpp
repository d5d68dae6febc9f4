#include "host_sim/lib/decode_types.hpp"

namespace imu_sim::decode {

void DecodeStats::note_problem(std::uint64_t offset, const std::string& what) {
    if (first_problem.empty()) {
        first_problem = "byte " + std::to_string(offset) + ": " + what;
    }
}

std::uint64_t SequenceTracker::accept(std::uint32_t sequence, std::uint32_t time_us,
                                      DecodeStats& stats) {
    if (have_last_) {
        const std::uint32_t expected = last_sequence_ + 1U; // wraps 0xFFFFFFFF -> 0
        const std::uint32_t jump = sequence - expected;     // modulo 2^32
        if (jump != 0U && jump < 0x80000000U) {
            ++stats.gaps;
            stats.frames_lost += jump;
        } else if (jump >= 0x80000000U) {
            ++stats.restarts;
            epoch_us_ = 0;
            last_time_us_ = time_us;
        }
        if (time_us < last_time_us_) {
            epoch_us_ += std::uint64_t{1} << 32U;
        }
    }
    have_last_ = true;
    last_sequence_ = sequence;
    last_time_us_ = time_us;
    return epoch_us_ + time_us;
}

const char* SequenceTracker::reject_backward_time(std::uint32_t sequence, std::uint32_t time_us) {
    if (!have_last_) {
        return nullptr;
    }
    const std::uint32_t advance = sequence - last_sequence_; // modulo 2^32
    const std::uint32_t forward_us = time_us - last_time_us_;
    if (advance == 0U || advance >= 0x80000000U || forward_us < 0x80000000U) {
        return nullptr; // a restart (accept() handles it), or time in order / wrapped
    }
    last_time_us_ = time_us;
    return "time_us goes back while the sequence moves on (damaged line?)";
}

} // namespace imu_sim::decode
