#pragma once
// Ctrl-C for the commands that run until stopped (decode, send): SIGINT, SIGTERM and SIGHUP set
// one flag that their loops poll, so the run ends like the end of its input, with every row kept
// and the summary printed.
#include <atomic>

namespace imu_sim {

/// The flag the signals set (cleared by install_stop_signals).
std::atomic<bool>& stop_requested();

/// Clears the flag and installs the handlers. No SA_RESTART: a blocked poll() or open() returns
/// at once with EINTR, and the loop sees the flag.
void install_stop_signals();

} // namespace imu_sim
