#pragma once
// The objects behind the board interface (board.hpp). Each firmware/boards/<board>/board.cpp
// defines them for its MCU (identity, clock tree, console USART, SysTick); the accessors over
// them are common (board_state.cpp), and so are init() and exit() of the QEMU boards
// (qemu_board.cpp), which differ only in these objects.
#include "firmware/boards/board.hpp"

namespace board::detail {
extern const Identity kIdentity;
extern hal::stm32::ClockTree g_tree; ///< set by init() on the real boards
extern hal::stm32::Usart g_console;
extern hal::cortex_m::SysTickClock g_clock;
} // namespace board::detail
