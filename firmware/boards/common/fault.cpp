// HardFault and unexpected-exception reporting over the console USART (polled, so it works with
// interrupts blocked). Under QEMU the run then ends with board::kExitHardFault; a real board
// resets after the report has left the UART.
#include <cstdint>

#include "firmware/boards/board.hpp"
#include "firmware/protocol/format.hpp"
#include "hal/cortex_m/mmio.hpp"
#include "hal/cortex_m/scb.hpp"

namespace {

void put(const char* text) {
    board::console().write(text);
}

void put_hex(const char* label, std::uint32_t value) {
    char text[12] = {};
    const std::size_t n = protocol::format_hex(text, value, 8);
    put(label);
    board::console().write(reinterpret_cast<const std::uint8_t*>(text), n);
}

std::uint32_t active_exception() {
    std::uint32_t ipsr = 0;
    __asm volatile("mrs %0, ipsr" : "=r"(ipsr));
    return ipsr & 0x1FFU;
}

} // namespace

/// Called with the stacked exception frame {r0, r1, r2, r3, r12, lr, pc, xpsr} (ARM DDI 0403E
/// B1.5.6) and 0 for a HardFault, 1 for any other unexpected exception.
extern "C" [[noreturn]] __attribute__((used)) void fault_report(const std::uint32_t* frame,
                                                                std::uint32_t kind) {
    const bool hard_fault = kind == 0U;
    put(hard_fault ? "\r\n*** HardFault" : "\r\n*** unexpected exception");
    put_hex(" ipsr=", active_exception());
    put_hex(" pc=", frame[6]);
    put_hex(" lr=", frame[5]);
    put_hex(" xpsr=", frame[7]);
    put_hex(" r0=", frame[0]);
#if defined(__ARM_ARCH_7M__) || defined(__ARM_ARCH_7EM__)
    // Fault status registers exist on Armv7-M only; reading them on Armv6-M would fault again.
    using hal::mmio::reg32;
    put_hex(" cfsr=", reg32(hal::cortex_m::SCB_CFSR));
    put_hex(" hfsr=", reg32(hal::cortex_m::SCB_HFSR));
    put_hex(" bfar=", reg32(hal::cortex_m::SCB_BFAR));
#endif
    put("\r\n");
    board::console().flush();
    if (board::identity().emulated) {
        board::exit(hard_fault ? board::kExitHardFault : board::kExitUnexpectedException);
    }
    for (std::uint32_t i = 0; i < 4'000'000U; ++i) { // let a terminal catch up before the reset
        __asm volatile("nop");
    }
    hal::cortex_m::system_reset();
}

// Both handlers find the frame on the stack that was active (EXC_RETURN bit 2: 0 = MSP,
// 1 = PSP) and tail-call fault_report. Written for Armv6-M, so it also assembles for the M0.
#define FAULT_TRAMPOLINE(KIND)                                                                     \
    __asm volatile("movs r0, #4\n\t"                                                               \
                   "mov r1, lr\n\t"                                                                \
                   "tst r0, r1\n\t"                                                                \
                   "beq 1f\n\t"                                                                    \
                   "mrs r0, psp\n\t"                                                               \
                   "b 2f\n"                                                                        \
                   "1:\n\t"                                                                        \
                   "mrs r0, msp\n"                                                                 \
                   "2:\n\t"                                                                        \
                   "movs r1, #" #KIND "\n\t"                                                       \
                   "ldr r2, =fault_report\n\t"                                                     \
                   "bx r2\n\t"                                                                     \
                   ".ltorg\n")

extern "C" __attribute__((naked)) void HardFault_Handler() {
    FAULT_TRAMPOLINE(0);
}
extern "C" __attribute__((naked)) void Default_Handler() {
    FAULT_TRAMPOLINE(1);
}

// Every other exception the firmware does not handle is reported as unexpected. A board or a
// driver overrides one by defining the handler (SysTick_Handler: hal/cortex_m/systick.cpp).
extern "C" {
void NMI_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void MemManage_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void BusFault_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void UsageFault_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void SVC_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
}
