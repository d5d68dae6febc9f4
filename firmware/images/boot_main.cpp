// Boot image: prints the banner (board, core, clock) and checks that the start-up code did its
// job (.data copied, .bss zeroed, static constructors run, FPU enabled, SysTick ticking). The
// exit code is the number of failed checks, so a QEMU run tells pass/fail by its status alone.
// It is imu-fw on the QEMU boards, which model no I2C: there replay-fw runs the application.
#include <cstdint>

#include "firmware/app/calibration_record.hpp"
#include "firmware/app/console_text.hpp"
#include "firmware/boards/board.hpp"
#include "hal/cortex_m/mmio.hpp"
#include "hal/cortex_m/scb.hpp"
#include "hal/ram_flash.hpp"

#ifndef FIRMWARE_VERSION
#error "FIRMWARE_VERSION must be defined by the build"
#endif

namespace {

volatile std::uint32_t g_data_probe = 0xC0FFEE42U; // in .data: must arrive copied from flash
volatile std::uint32_t g_bss_probe;                // in .bss: must arrive zeroed
volatile std::uint32_t g_ctor_source = 7U;
std::uint32_t g_ctor_probe = 0;

struct ConstructorProbe {
    // Reads a volatile, so the compiler cannot turn this into constant initialisation.
    ConstructorProbe() { g_ctor_probe = g_ctor_source * 6U; }
};
ConstructorProbe g_constructor_probe;

int g_failures = 0;

void check(const char* name, bool ok) {
    auto& out = board::console();
    app::put(out, "  ");
    app::put(out, name);
    app::put(out, ok ? ": ok\r\n" : ": FAILED\r\n");
    if (!ok) {
        ++g_failures;
    }
}

bool fpu_works() {
#if defined(__ARM_FP)
    const bool enabled =
        (hal::mmio::reg32(hal::cortex_m::SCB_CPACR) & (0xFU << 20)) == (0xFU << 20);
    volatile float a = 1.5F;
    volatile float b = 2.25F;
    const float product = a * b;
    return enabled && product > 3.374F && product < 3.376F;
#else
    return true; // no FPU on this core: nothing to enable
#endif
}

bool systick_ticks() {
    auto& clock = board::clock();
    const std::uint64_t start = clock.now_us();
    clock.delay_us(2'000);
    const std::uint64_t elapsed = clock.now_us() - start;
    app::put(board::console(), "  systick: 2000 us delay measured as ");
    app::put_u64(board::console(), elapsed);
    app::put(board::console(), " us\r\n");
    return elapsed >= 2'000 && elapsed < 1'000'000;
}

/// now_us() must never go backwards, also across millisecond wraps (where the counter reloads
/// before the interrupt has counted the millisecond): read it back to back for 20 ms.
bool systick_monotonic() {
    auto& clock = board::clock();
    std::uint64_t last = clock.now_us();
    const std::uint64_t end = last + 20'000;
    for (std::uint32_t reads = 0; last < end && reads < 10'000'000U; ++reads) {
        const std::uint64_t now = clock.now_us();
        if (now < last) {
            return false;
        }
        last = now;
    }
    return last >= end;
}

/// The calibration record on this core, in the RAM flash model the QEMU boards keep it in (QEMU
/// models no flash controller): saved and loaded back, a damaged copy refused by its CRC, an
/// erased region read as no record, and a save cut before its commit mark read as incomplete.
hal::RamFlash<1024> g_flash;

bool calibration_record() {
    app::CalibrationRecord r;
    r.who_am_i = 0x68;
    r.gyro_range = mpu6050::GyroRange::Dps500;
    r.accel_range = mpu6050::AccelRange::G4;
    r.values.accel_offset[0] = -123456;
    r.values.gyro_gain[2][1] = 4321;
    if (!app::save_record(g_flash, r).ok()) {
        return false;
    }
    const auto back = app::load_record(g_flash);
    const bool round_trip = back.ok() && back.value().values.accel_offset[0] == -123456 &&
                            back.value().values.gyro_gain[2][1] == 4321 &&
                            back.value().gyro_range == mpu6050::GyroRange::Dps500;
    std::uint8_t bytes[app::kRecordBytes];
    app::encode_record(r, bytes);
    bytes[50] ^= 0x01U;
    const auto damaged = app::decode_record(bytes);
    (void)g_flash.erase();
    const auto erased = app::load_record(g_flash);
    app::encode_record(r, bytes);
    (void)g_flash.program(4, bytes + 4, app::kRecordBytes - 4); // no commit mark
    const auto interrupted = app::load_record(g_flash);
    return round_trip && !damaged.ok() && damaged.error() == app::RecordError::Crc &&
           !erased.ok() && erased.error() == app::RecordError::Empty && !interrupted.ok() &&
           interrupted.error() == app::RecordError::Incomplete;
}

} // namespace

int app_main() {
    board::init();
    auto& out = board::console();
    const auto& id = board::identity();
    const auto& tree = board::clock_tree();

    app::put(out, "\r\nmpu6050-attitude " FIRMWARE_VERSION "\r\n");
    app::put(out, "board: ");
    app::put(out, id.board);
    app::put(out, "\r\nmcu: ");
    app::put(out, id.mcu);
    app::put(out, "\r\ncore: ");
    app::put(out, id.core);
    app::put(out, "\r\nclock: ");
    app::put_u64(out, tree.sysclk_hz);
    app::put(out, " Hz (");
    app::put(out, hal::stm32::to_string(tree.source));
    app::put(out, ")\r\n");
    if (tree.fault != hal::stm32::ClockFault::None) {
        app::put(out, "clock fault: ");
        app::put(out, hal::stm32::to_string(tree.fault));
        app::put(out, ", running on the internal oscillator\r\n");
    }

    app::put(out, "boot self-test:\r\n");
    check(".data initialised", g_data_probe == 0xC0FFEE42U);
    check(".bss zeroed", g_bss_probe == 0U);
    check("static constructors ran", g_ctor_probe == 42U);
    check("fpu", fpu_works());
    check("systick time base", systick_ticks());
    check("systick monotonic across wraps", systick_monotonic());
    check("calibration record (RAM flash model)", calibration_record());
    app::put(out, g_failures == 0 ? "boot: PASS\r\n" : "boot: FAIL\r\n");
    out.flush();
    return g_failures;
}
