// replay_through_app() on a trace whose bus gets stuck for good part-way: it must stop and say
// where (the driver no longer touches the bus once recovery failed), not spin for ever.
#include <gtest/gtest.h>

#include <string>

#include "host_sim/lib/app_replay.hpp"
#include "host_sim/lib/replay_input.hpp"

namespace {

using hal::host::TraceOp;
using hal::host::TraceRecord;
using hal::host::TraceStatus;

/// Index of the n-th 14-byte sample read (0-based) in the trace.
std::size_t nth_sample_read(const hal::host::Trace& t, int n) {
    for (std::size_t i = 0; i < t.records.size(); ++i) {
        if (t.records[i].op == TraceOp::WriteRead && t.records[i].rx.size() == 14U && n-- == 0) {
            return i;
        }
    }
    return t.records.size();
}

TEST(AppReplay, StopsWithTheLineWhenTheBusStaysStuckAfterRecovery) {
    const std::string path = std::string(TEST_DATA_DIR) + "/e2e/broad_02_first70s.csv.gz";
    auto input = imu_sim::load_replay_input(path);
    ASSERT_TRUE(input.trace) << input.error;
    hal::host::Trace trace = *input.trace;
    const std::size_t k = nth_sample_read(trace, 100);
    ASSERT_LT(k + 1000U, trace.records.size());
    // The read finds the bus stuck; the driver recovers at once, and the recovery fails too.
    trace.records[k].rx.clear();
    trace.records[k].status = TraceStatus::failed(hal::I2cError::BusBusy);
    TraceRecord recover;
    recover.t_us = trace.records[k].t_us + 100U;
    recover.op = TraceOp::Recover;
    recover.status = TraceStatus::failed(hal::I2cError::BusBusy);
    trace.records.insert(trace.records.begin() + static_cast<long>(k) + 1, recover);
    for (std::size_t i = 0; i < trace.records.size(); ++i) {
        trace.records[i].line = static_cast<long>(i) + 2; // as if read from a file
    }

    imu_sim::AppReplayOptions options;
    const auto r = imu_sim::replay_through_app(trace, "stuck.trace", options);
    EXPECT_TRUE(r.health.fatal);
    EXPECT_EQ(r.records, k + 2U); // everything up to the failed recovery, nothing after it
    const std::string where = "stuck.trace:" + std::to_string(k + 4U) + ": ";
    EXPECT_EQ(r.error.rfind(where, 0), 0U) << r.error;
    EXPECT_NE(r.error.find("gave up"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(std::to_string(trace.records.size() - k - 2U) + " records"),
              std::string::npos)
        << r.error;
    // Every sample before the fault was delivered: 100 burst reads, the first of them the
    // bring-up's discarded one.
    EXPECT_EQ(r.counters.samples, 99U);
}

} // namespace
