#pragma once
// The Cortex-M vector table (ARM DDI 0403E B1.5.3): initial stack pointer, 15 system exception
// vectors, then the device's interrupt vectors. Each board places one in `.isr_vector`.
#include <cstddef>

extern "C" {
using ExceptionHandler = void (*)();
extern char _estack[]; // linker script: end of RAM, the initial main stack pointer

void Reset_Handler();
void NMI_Handler();
void HardFault_Handler();
void MemManage_Handler();
void BusFault_Handler();
void UsageFault_Handler();
void SVC_Handler();
void DebugMon_Handler();
void PendSV_Handler();
void SysTick_Handler();
void Default_Handler();
}

namespace board {

template <std::size_t IrqCount> struct VectorTable {
    void* initial_sp;
    ExceptionHandler system[15];
    ExceptionHandler irq[IrqCount];
};

/// Every device interrupt goes to Default_Handler, which reports it as unexpected: the firmware
/// is polled and enables no device interrupt.
template <std::size_t IrqCount> constexpr VectorTable<IrqCount> make_vector_table() {
    VectorTable<IrqCount> table{_estack,
                                {Reset_Handler, NMI_Handler, HardFault_Handler, MemManage_Handler,
                                 BusFault_Handler, UsageFault_Handler, nullptr, nullptr, nullptr,
                                 nullptr, SVC_Handler, DebugMon_Handler, nullptr, PendSV_Handler,
                                 SysTick_Handler},
                                {}};
    for (std::size_t i = 0; i < IrqCount; ++i) {
        table.irq[i] = Default_Handler;
    }
    return table;
}

} // namespace board
