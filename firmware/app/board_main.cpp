// The application on a real board: banner, I2C1 and the MPU-6050 brought up (the calibration
// record in the board's flash region loaded at the first bring-up), then the timer-paced sample
// loop with UART commands between samples. Text output by default, so a serial terminal shows it
// at once (`mode binary` switches to framed packets).
#include <cstdint>
#include <new> // placement new only: the application lives in static storage

#include "firmware/app/application.hpp"
#include "firmware/app/console_text.hpp"
#include "firmware/app/filter_bank.hpp"
#include "firmware/boards/board.hpp"

#if defined(FIRMWARE_BOARD_STM32F411)
#include "hal/stm32f4/flash.hpp"
#include "hal/stm32f4/i2c.hpp"
using I2cBus = hal::stm32f4::I2c1;
using CalibrationFlash = hal::stm32f4::FlashSector7; // the last sector (stm32f411ce.ld)
#elif defined(FIRMWARE_BOARD_STM32F103)
#include "hal/stm32f1/flash.hpp"
#include "hal/stm32f1/i2c.hpp"
using I2cBus = hal::stm32f1::I2c1;
using CalibrationFlash = hal::stm32f1::FlashPage63; // the last page (stm32f103c8.ld)
#else
#error "board_main.cpp is for the real boards (FIRMWARE_BOARD_STM32F411 or _STM32F103)"
#endif

#if defined(FIRMWARE_FILTER_FLOAT)
using Scalar = float;
#else
using Scalar = fusion::fixed::Q24;
#endif
using Filters = app::FilterBank<Scalar>;

#ifndef FIRMWARE_VERSION
#error "FIRMWARE_VERSION must be defined by the build"
#endif

namespace {
using Clock = hal::cortex_m::SysTickClock;
/// The board's settings, stated once: the sensor at the driver's defaults (200 Hz, +-500 dps,
/// +-4 g, DLPF 98 Hz, no FIFO), the filters at theirs, and text output, so that a serial terminal
/// shows it at once (`mode binary` switches to framed packets), at the console's baud rate.
constexpr app::AppSettings board_settings() {
    app::AppSettings s{};
    s.mode = protocol::OutputMode::Text;
    s.baud = board::kConsoleBaud;
    return s;
}
constexpr app::AppSettings kSettings = board_settings();
static_assert(app::is_valid(kSettings));
/// The filter coefficients from those settings, at compile time (no float maths at run time on
/// a core without an FPU; the float boards still change the gain with `beta`).
constexpr Filters::Coefficients kFilterCoefficients = Filters::coefficients(kSettings.filters);
/// The calibration applied in the filter's scalar type (sensor_calibration.hpp), kept in flash.
using App = app::Application<I2cBus, Clock, hal::stm32::Usart, Filters,
                             mpu6050::CalibrationModel<Scalar>, CalibrationFlash>;

constexpr std::uint32_t kI2cHz = 400'000;
alignas(I2cBus) unsigned char g_i2c_storage[sizeof(I2cBus)];
alignas(App) unsigned char g_app_storage[sizeof(App)];
CalibrationFlash g_calibration_flash;

void banner() {
    auto& out = board::console();
    const auto& tree = board::clock_tree();
    app::put(out, "\r\n# mpu6050-attitude " FIRMWARE_VERSION " on ");
    app::put(out, board::identity().board);
    app::put(out, " (");
    app::put(out, board::identity().core);
    app::put(out, ", ");
    app::put_u64(out, tree.sysclk_hz);
    app::put(out, " Hz)\r\n");
    if (tree.fault != hal::stm32::ClockFault::None) {
        app::put(out, "# clock fault: ");
        app::put(out, hal::stm32::to_string(tree.fault));
        app::put(out, ", running on the internal oscillator\r\n");
    }
}
} // namespace

int app_main() {
    board::init();
    banner();
    auto& clock = board::clock();
    I2cBus* i2c = new (g_i2c_storage) I2cBus{clock, board::clock_tree().apb1_hz, kI2cHz};
    if (!i2c->init().ok()) {
        app::put(board::console(), "# i2c bus stuck: check the SDA/SCL pull-ups\r\n");
    }
    App* application =
        new (g_app_storage) App{*i2c, clock, board::console(), kSettings, kFilterCoefficients};
    application->attach_storage(g_calibration_flash);

    // Bring-up, retried for ever with the back-off inside (a sensor plugged in later is found).
    while (!application->bring_up().ok()) {
        application->poll_commands(board::console());
    }
    // Timer-paced loop: one read per sample period; a late loop shows up as missed samples.
    const std::uint32_t period = application->period_us();
    std::uint64_t deadline = clock.now_us();
    for (;;) {
        deadline += period;
        while (clock.now_us() < deadline) {
            application->poll_commands(board::console());
        }
        if (clock.now_us() > deadline + std::uint64_t{4} * period) {
            // Far behind (a re-initialisation stalled): resynchronise and wait a whole period,
            // so the next read gets a new sample rather than the one the re-init just read.
            deadline = clock.now_us();
            continue;
        }
        (void)application->step();
    }
}
