// init() and exit() of the QEMU boards. QEMU models no RCC, GPIO or baud timing: the clock tree
// is the fixed one the board's board.cpp states, SysTick runs at its core clock, and the run ends
// through semihosting, so QEMU exits with the firmware's code.
#include "firmware/boards/common/board_state.hpp"
#include "hal/semihosting/semihosting.hpp"

namespace board {

void init() {
    (void)detail::g_clock.start(detail::g_tree.sysclk_hz);
    (void)detail::g_console.configure(detail::g_tree.apb2_hz, kConsoleBaud);
}

void exit(int code) {
    hal::semihosting::exit(code);
}

} // namespace board
