#pragma once
// The stop request of the commands that read a live stream (decode, live): SIGINT, SIGTERM and
// SIGHUP set a flag that the command's loop checks, so the run ends like the end of its input,
// every row so far kept and the summary printed. No SA_RESTART: a blocked poll() or open()
// returns at once with EINTR, and the loop sees the flag.
#include <atomic>

namespace imu_sim {

/// The flag, cleared; the three signals set it from now on. The command may set it too (a
/// failed write stops the run).
std::atomic<bool>& install_stop_signals();

} // namespace imu_sim
