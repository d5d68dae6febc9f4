// The board interface's accessors over the objects each board.cpp defines (board_state.hpp).
#include "firmware/boards/common/board_state.hpp"

namespace board {

const Identity& identity() {
    return detail::kIdentity;
}
const hal::stm32::ClockTree& clock_tree() {
    return detail::g_tree;
}
hal::stm32::Usart& console() {
    return detail::g_console;
}
hal::cortex_m::SysTickClock& clock() {
    return detail::g_clock;
}

} // namespace board
