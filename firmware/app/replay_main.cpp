// Replay image for the emulated boards: the whole stack (driver, filter, protocol, UART) over a
// register trace that QEMU's semihosting serves from the host (hal/semihosting/trace_bus.hpp).
// Command line (QEMU `-semihosting-config enable=on,target=native,arg=TRACE[,arg=FILTER]`):
// the trace path and optionally the filter name. Output: the binary protocol on USART1, one
// frame per sample. Exit 0 when the whole trace was replayed, 2 on bad arguments or trace, 3 on a
// transaction that does not match the trace.
#include <cstdint>
#include <new> // placement new only: constructs the application in static storage

#include "firmware/app/application.hpp"
#include "firmware/app/replay_settings.hpp"
#include "firmware/boards/board.hpp"
#include "hal/semihosting/trace_bus.hpp"

#if defined(FIRMWARE_FILTER_FLOAT)
using Filters = app::FloatFilters;
#else
using Filters = app::FixedFilters;
#endif

namespace {
using Bus = hal::semihosting::TraceBus;
using Clock = hal::semihosting::TraceClock;
using App = app::Application<Bus, Clock, hal::stm32::Usart, Filters>;

Bus g_bus;
alignas(App) unsigned char g_app_storage[sizeof(App)];

void say(const char* text) {
    std::size_t n = 0;
    while (text[n] != '\0') {
        ++n;
    }
    std::uint8_t bytes[protocol::kMaxOutputBytes] = {};
    board::console().write(bytes, protocol::encode_message(protocol::OutputMode::Binary, text,
                                                           n > 96 ? 96 : n, bytes));
}

bool same_word(const char* a, const char* b) {
    std::size_t i = 0;
    for (; a[i] != '\0' && b[i] != '\0'; ++i) {
        if (a[i] != b[i]) {
            return false;
        }
    }
    return a[i] == b[i];
}
} // namespace

int app_main() {
    board::init();
    char cmdline[160] = {};
    if (hal::semihosting::command_line(cmdline, sizeof cmdline) < 0 || cmdline[0] == '\0') {
        say("replay: no trace given (QEMU -semihosting-config ...,arg=TRACE)");
        return 2;
    }
    // "TRACE [FILTER]": split at the first space.
    char* filter_name = nullptr;
    for (char* p = cmdline; *p != '\0'; ++p) {
        if (*p == ' ') {
            *p = '\0';
            filter_name = p + 1;
            break;
        }
    }
    if (!g_bus.open(cmdline)) {
        say("replay: cannot open the trace");
        return 2;
    }
    if (!g_bus.read_header()) {
        say(g_bus.failed() ? g_bus.error_what() : "replay: the trace has no record");
        return 2;
    }
    const auto& config = g_bus.config();
    const auto settings =
        app::replay_settings(config.gyro_fs_dps, config.accel_fs_g, config.sample_rate_hz);
    if (!settings.ok) {
        say(settings.error);
        return 2;
    }
    static Clock clock{g_bus};
    App* application = new (g_app_storage) App{g_bus, clock, board::console(), settings.settings};
    if (filter_name != nullptr && *filter_name != '\0') {
        bool known = false;
        for (auto choice : {app::FilterChoice::Classic, app::FilterChoice::Robust,
                            app::FilterChoice::ClassicFixed, app::FilterChoice::RobustFixed}) {
            if (same_word(filter_name, app::to_string(choice))) {
                known = application->filters().select(choice);
            }
        }
        if (!known) {
            say("replay: that filter is not in this image");
            return 2;
        }
    }
    if (!application->bring_up().ok()) {
        return g_bus.failed() ? 3 : 4;
    }
    while (!g_bus.at_end() && !g_bus.failed()) {
        (void)application->step();
    }
    board::console().flush();
    return g_bus.failed() ? 3 : 0;
}
