#include "host_sim/lib/stop_signals.hpp"

#include <csignal>
#include <initializer_list>

namespace imu_sim {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int /*signal*/) {
    g_stop.store(true);
}

} // namespace

std::atomic<bool>& install_stop_signals() {
    g_stop.store(false);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
        sigaction(s, &sa, nullptr);
    }
    return g_stop;
}

} // namespace imu_sim
