#pragma once
// The board's calibration workflow behind the `cal` commands (docs/calibration.md, "On the
// board"): the calibration in use (drivers/mpu6050/sensor_calibration.hpp, applied by the sample
// loop before the filter), where it came from, what was moved into the sensor's own offset
// registers, the six-position session, and the record in the board's flash region
// (calibration_record.hpp).
//   cal [N]     gyro bias at rest (N samples) into the calibration in use; in an image without a
//               calibration model (the QEMU replay image) into the sensor's offset registers
//   cal six     start the six-position session; `cal stop` ends it
//   cal show    the calibration in use and its source
//   cal save    the record written to flash;  cal erase  the record erased (and none in use)
//   cal chip    the offsets moved into the sensor's own offset registers
//   cal KEY V   one value set (Q7.24; `imu-sim calibrate --commands` writes the lines for a
//               calibration computed on the host, cross-axis terms and gyro gain included)
// Replies that end a command start with "ok:" or "error:" and come last (imu-sim send waits for
// them); the lines of `cal show` and the six-position progress come before or in between.
// `Flash` is a flash region (hal/flash.hpp) or NoFlash (no storage in the image).
#include <cstdint>
#include <type_traits>

#include "drivers/mpu6050/calibration.hpp"
#include "drivers/mpu6050/six_position.hpp"
#include "firmware/app/accel_offset_registers.hpp"
#include "firmware/app/calibration_record.hpp"
#include "firmware/app/command_types.hpp"
#include "firmware/app/output_stage.hpp"
#include "firmware/protocol/format.hpp"

namespace app {

/// No flash region: the image keeps no record.
struct NoFlash {};

/// Where the calibration in use came from.
enum class CalibrationSource : std::uint8_t { None, Flash, Measured, Set };

template <class Loop, class Output, class Flash> class CalibrationControl {
    using Model = typename Loop::CalibrationType;

    /// What an image with a calibration model keeps (an image without keeps nothing: no RAM and
    /// no start-up code for it in the QEMU replay image).
    struct State {
        mpu6050::CalibrationQ24 values{};
        CalibrationSource source = CalibrationSource::None;
        mpu6050::SixPosition six{};
        bool six_active = false;
        bool loaded = false;
        /// What `cal chip` put into the accelerometer offset registers.
        AccelOffsetRegisters accel_registers{};
    };
    struct NoState {};

  public:
    /// The image applies a calibration (else `cal` can only write the sensor's registers).
    static constexpr bool kModel = !std::is_same_v<Model, mpu6050::NoCalibration>;
    /// The image keeps a record in flash.
    static constexpr bool kStorage = !std::is_same_v<Flash, NoFlash>;

    CalibrationControl(Loop& loop, Output& output) : loop_{loop}, output_{output} {}

    void attach(Flash& flash) {
        static_assert(kStorage, "an image with a flash region");
        flash_ = &flash;
    }

    /// At the first bring-up: the stored record, if it is valid and was measured on this sensor
    /// at these ranges (with what it put into the sensor's registers); otherwise the reason, and
    /// nothing applied.
    void load() {
        if constexpr (kStorage && kModel) {
            if (flash_ == nullptr || state_.loaded) {
                return;
            }
            state_.loaded = true;
            const auto& cfg = loop_.sensor().config();
            const auto r = matching_record(load_record(*flash_), loop_.sensor().device().who_am_i,
                                           cfg.gyro_range, cfg.accel_range);
            if (!r.ok()) {
                output_.message("calibration not applied: ", to_string(r.error()));
                return;
            }
            use(r.value().values, CalibrationSource::Flash);
            const CalibrationRecord& rec = r.value();
            if (any_nonzero(rec.chip_gyro) || any_nonzero(rec.chip_accel_delta)) {
                if (const auto s = loop_.sensor().set_gyro_offsets(rec.chip_gyro); !s.ok()) {
                    (void)refuse_chip("calibration loaded; gyro registers not written: ",
                                      s.error().code);
                    return;
                }
                if (const auto s =
                        state_.accel_registers.apply(loop_.sensor(), rec.chip_accel_delta);
                    !s.ok()) {
                    (void)refuse_chip("calibration loaded; accel registers not written: ",
                                      s.error().code);
                    return;
                }
            }
            output_.message("calibration loaded from flash", "");
        }
    }

    /// `cal [N]`: false (and the reason sent) when refused.
    bool gyro(std::uint32_t samples) {
        mpu6050::CalibrationOptions options;
        if (samples != 0U) { // the parser bounds it to kMaxCalibrationSamples
            options.samples = static_cast<std::uint16_t>(
                samples > kMaxCalibrationSamples ? kMaxCalibrationSamples : samples);
        }
        output_.message("calibrating: keep the sensor still", "");
        bool ok = false;
        if constexpr (kModel) {
            const auto r = loop_.sensor().measure_still(options, Loop::Sensor::Axes::Board);
            ok = report_refusal(r.ok(), r.ok() ? mpu6050::ErrorCode::NotReady : r.error().code);
            if (ok) {
                mpu6050::CalibrationQ24 c = state_.values;
                for (unsigned i = 0; i < 3U; ++i) {
                    c.gyro_offset[i] =
                        r.value().gyro_mean(i, loop_.sensor().config().gyro_range).raw();
                }
                use(c, CalibrationSource::Measured);
                report_gyro("ok: gyro bias mdps");
            }
        } else {
            const auto r = loop_.sensor().calibrate_gyro_bias(options);
            ok = report_refusal(r.ok(), r.ok() ? mpu6050::ErrorCode::NotReady : r.error().code);
            if (ok) {
                output_.message("ok: gyro offsets written", "");
            }
        }
        if (ok) {
            loop_.filters().reset();
        }
        loop_.restart(); // the measurement held the loop, refused or not
        return ok;
    }

    /// `cal six`.
    bool six() {
        if constexpr (kModel) {
            const std::uint32_t per_second = 1'000'000U / loop_.period_us();
            state_.six = mpu6050::SixPosition{
                static_cast<std::uint16_t>(per_second > 2000U ? 2000U : per_second)};
            state_.six_active = true;
            output_.message("ok: six-position: hold each face still for 2 s; missing:",
                            missing_text().text);
            return true;
        }
        return unavailable("six-position needs a calibration model (not in this image)");
    }

    /// `cal stop`.
    bool stop() {
        if constexpr (kModel) {
            if (state_.six_active) {
                state_.six_active = false;
                output_.message("ok: six-position stopped, calibration unchanged", "");
                return true;
            }
        }
        output_.message("error: ", "no six-position session running");
        return false;
    }

    /// A sample of the loop (board axes): the six-position session's input, and the moment to
    /// write the accelerometer offset registers again after the sensor was reset.
    void on_sample(const mpu6050::Sample& s) {
        if constexpr (kModel) {
            if (state_.accel_registers.needs_rewrite(loop_.sensor())) {
                rewrite_accel_delta();
            }
            if (!state_.six_active) {
                return;
            }
            const mpu6050::SixPosition::Event e = state_.six.add(s);
            if (e.kind == mpu6050::SixPosition::Event::Kind::None) {
                return;
            }
            Reply r;
            r << "six-position: " << mpu6050::face_name(e.face)
              << " captured; missing:" << missing_text().text;
            output_.reply(r);
            if (e.kind == mpu6050::SixPosition::Event::Kind::Done) {
                state_.six_active = false;
                use(state_.six.result(state_.values), CalibrationSource::Measured);
                report_accel();
                loop_.filters().reset();
                loop_.restart();
            }
        } else {
            (void)s;
        }
    }

    /// `cal show`: every value as the `cal KEY VALUE` line that sets it (so a board's
    /// calibration can be copied back or to another board), what is in the sensor's registers,
    /// then the summary: the reply, last.
    bool show() {
        if constexpr (kModel) {
            constexpr const char* kSources[4] = {"none", "flash", "measured", "set"};
            for (std::size_t k = 0; k < kCalibrationValues; ++k) {
                Reply r;
                r << "cal " << value_key(k).text << " " << Signed{value_at(state_.values, k)};
                output_.reply(r);
            }
            Reply chip;
            chip << "sensor registers: gyro";
            for (const std::int16_t v : loop_.sensor().gyro_offsets()) {
                chip << " " << Signed{v};
            }
            chip << " accel change";
            for (const std::int16_t v : state_.accel_registers.delta()) {
                chip << " " << Signed{v};
            }
            output_.reply(chip);
            const auto& cfg = loop_.sensor().config();
            char hex[5];
            hex[protocol::format_hex(hex, loop_.sensor().device().who_am_i, 2)] = '\0';
            output_.reply(
                Reply{} << "ok: cal in use " << kSources[static_cast<unsigned>(state_.source)]
                        << ", sensor " << hex << ", +-"
                        << std::uint32_t(mpu6050::gyro_full_scale_dps(cfg.gyro_range)) << " dps, +-"
                        << std::uint32_t(mpu6050::accel_full_scale_g(cfg.accel_range)) << " g"
                        << (state_.six_active ? ", six-position running" : ""));
            return true;
        }
        return unavailable("no calibration model in this image");
    }

    /// `cal save`: the calibration in use and the sensor registers' part, with the sensor it
    /// was measured on (so the sensor must be up).
    bool save() {
        if constexpr (kStorage && kModel) {
            if (flash_ != nullptr) {
                if (!loop_.sensor().ready()) {
                    return unavailable("sensor not ready: nothing saved");
                }
                CalibrationRecord r;
                r.who_am_i = loop_.sensor().device().who_am_i;
                r.gyro_range = loop_.sensor().config().gyro_range;
                r.accel_range = loop_.sensor().config().accel_range;
                r.values = state_.values;
                for (unsigned i = 0; i < 3U; ++i) {
                    r.chip_gyro[i] = loop_.sensor().gyro_offsets()[i];
                    r.chip_accel_delta[i] = state_.accel_registers.delta()[i];
                }
                if (state_.source == CalibrationSource::None && !any_nonzero(r.chip_gyro) &&
                    !any_nonzero(r.chip_accel_delta)) {
                    return unavailable("nothing to save");
                }
                const hal::FlashStatus s = save_record(*flash_, r);
                loop_.restart(); // the erase stalled the core: the next dt is the nominal one
                return report_flash(s, "ok: calibration saved");
            }
        }
        return unavailable("no calibration storage in this image");
    }

    /// `cal erase`: the record erased, then none in use (the sensor's registers back to their
    /// factory values too).
    bool erase() {
        if constexpr (kStorage && kModel) {
            if (flash_ != nullptr) {
                const hal::FlashStatus s = flash_->erase();
                loop_.restart();
                if (!s.ok()) {
                    return report_flash(s, "");
                }
                use(mpu6050::CalibrationQ24{}, CalibrationSource::None);
                loop_.filters().reset();
                if (!clear_chip()) {
                    return false;
                }
                output_.message("ok: calibration erased, none in use", "");
                return true;
            }
        }
        return unavailable("no calibration storage in this image");
    }

    /// `cal chip`: the offsets of the calibration in use into the sensor's own offset
    /// registers (the gyro's, at the same addresses on both families, and the accelerometer's,
    /// at its family's), and out of the calibration; the gains stay in it. The accelerometer
    /// registers step by 0.98 mg (bit 0 is the part's), so up to 0.49 mg is left uncorrected.
    /// What did not reach the registers stays in the calibration.
    bool chip() {
        if constexpr (kModel) {
            auto& sensor = loop_.sensor();
            if (!sensor.ready()) {
                return unavailable("sensor not ready");
            }
            const mpu6050::AxisRemap& remap = sensor.config().remap;
            const std::int16_t(&old)[3] = sensor.gyro_offsets();
            std::int16_t gyro[3] = {old[0], old[1], old[2]};
            const std::int16_t(&kept)[3] = state_.accel_registers.delta();
            std::int16_t accel[3] = {kept[0], kept[1], kept[2]};
            for (unsigned i = 0; i < 3U; ++i) {
                // Board axis i is chip axis source[i], negated or not.
                const unsigned c = remap.source[i] % 3U;
                const auto chip_axis = [&remap, i](std::int32_t v) {
                    return fusion::fixed::Q24::from_raw(remap.negate[i] ? -v : v);
                };
                gyro[c] = mpu6050::saturate16(
                    old[c] + mpu6050::gyro_offset_units(chip_axis(state_.values.gyro_offset[i])));
                accel[c] = mpu6050::saturate16(accel[c] + mpu6050::accel_offset_delta(chip_axis(
                                                              state_.values.accel_offset[i])));
            }
            if (const auto s = sensor.set_gyro_offsets(gyro); !s.ok()) {
                return refuse_chip("error: offset registers not written: ", s.error().code);
            }
            mpu6050::CalibrationQ24 c = state_.values;
            for (std::int32_t& v : c.gyro_offset) {
                v = 0;
            }
            use(c, state_.source);
            if (const auto s = state_.accel_registers.apply(sensor, accel); !s.ok()) {
                loop_.restart();
                return refuse_chip("error: accel registers not written (gyro's are): ",
                                   s.error().code);
            }
            for (std::int32_t& v : c.accel_offset) {
                v = 0;
            }
            use(c, state_.source);
            loop_.filters().reset();
            loop_.restart();
            output_.message("ok: offsets in the sensor's registers", "");
            return true;
        }
        return unavailable("no calibration model in this image");
    }

    /// `cal KEY VALUE`: value `index` (record order) of the calibration in use.
    bool set(std::uint32_t index, const Decimal& value) {
        if constexpr (kModel) {
            mpu6050::CalibrationQ24 c = state_.values;
            value_at(c, index % kCalibrationValues) = value.mantissa;
            use(c, CalibrationSource::Set);
            loop_.restart();
            output_.message("ok: calibration value set", "");
            return true;
        }
        (void)index;
        (void)value;
        return unavailable("no calibration model in this image");
    }

    [[nodiscard]] CalibrationSource source() const { return state_.source; }
    [[nodiscard]] const mpu6050::CalibrationQ24& values() const { return state_.values; }
    [[nodiscard]] bool six_running() const { return state_.six_active; }
    [[nodiscard]] const std::int16_t (&accel_delta() const)[3] {
        return state_.accel_registers.delta();
    }

  private:
    void use(const mpu6050::CalibrationQ24& c, CalibrationSource source) {
        state_.values = c;
        state_.source = c.is_identity() ? CalibrationSource::None : source;
        if constexpr (kModel) {
            loop_.set_calibration(Model::from_q24(c));
        }
    }

    /// After a reset of the sensor (its factory trim is back): the change written again, or,
    /// when that fails, taken back into the calibration, so that the samples stay corrected.
    void rewrite_accel_delta() {
        const std::int16_t(&kept)[3] = state_.accel_registers.delta();
        const std::int16_t delta[3] = {kept[0], kept[1], kept[2]};
        if (state_.accel_registers.rewrite(loop_.sensor()).ok()) {
            return;
        }
        mpu6050::CalibrationQ24 c = state_.values;
        const mpu6050::AxisRemap& remap = loop_.sensor().config().remap;
        for (unsigned i = 0; i < 3U; ++i) {
            // -delta / 2048 g in Q7.24 is -delta * 8192, in chip axis source[i].
            const std::int32_t g = -std::int32_t{delta[remap.source[i] % 3U]} * 8192;
            c.accel_offset[i] += remap.negate[i] ? -g : g;
        }
        state_.accel_registers.drop();
        use(c, state_.source);
        output_.message("error: accel registers not rewritten after a reset: ",
                        "corrected in software instead");
    }

    /// The sensor's offset registers back to none (gyro 0, accelerometer factory trim).
    bool clear_chip() {
        auto& sensor = loop_.sensor();
        const std::int16_t zero[3] = {0, 0, 0};
        if (sensor.has_gyro_offsets() || any_nonzero(state_.accel_registers.delta())) {
            if (const auto s = sensor.set_gyro_offsets(zero); !s.ok()) {
                return refuse_chip("error: registers not cleared: ", s.error().code);
            }
            if (const auto s = state_.accel_registers.apply(sensor, zero); !s.ok()) {
                return refuse_chip("error: registers not cleared: ", s.error().code);
            }
        }
        return true;
    }

    bool refuse_chip(const char* what, mpu6050::ErrorCode code) {
        output_.message(what, mpu6050::to_string(code));
        return false;
    }

    bool unavailable(const char* why) {
        output_.message("error: ", why);
        return false;
    }

    bool report_refusal(bool ok, mpu6050::ErrorCode code) {
        if (!ok) {
            output_.message("error: calibration refused: ", mpu6050::to_string(code));
        }
        return ok;
    }

    bool report_flash(const hal::FlashStatus& s, const char* done) {
        if (s.ok()) {
            output_.message(done, "");
            return true;
        }
        output_.message("error: flash: ", hal::to_string(s.error()));
        return false;
    }

    Reply missing_text() const {
        Reply r;
        const std::uint8_t got = state_.six.captured();
        for (unsigned f = 0; f < 6U; ++f) {
            if ((got & (1U << f)) == 0U) {
                r << " " << mpu6050::face_name(f);
            }
        }
        if (got == mpu6050::kAllFaces) {
            r << " none";
        }
        r.text[r.n < sizeof r.text ? r.n : sizeof r.text - 1] = '\0';
        return r;
    }

    /// Micro-units of a Q7.24 value (1e6 / 2^24 = 15625 / 262144).
    static std::int32_t micro(std::int32_t q24) {
        return static_cast<std::int32_t>(
            mpu6050::round_div(static_cast<std::int64_t>(q24) * 15625, 262144));
    }

    /// The key of value k in the record's order: ao0..ao2, ag00..ag22, go0..go2, gg00..gg22.
    static Reply value_key(std::size_t k) {
        Reply r;
        const bool gyro = k >= 12U;
        const std::size_t i = gyro ? k - 12U : k;
        const char part[2] = {gyro ? 'g' : 'a', '\0'};
        r << part;
        if (i < 3U) {
            r << "o" << static_cast<std::uint32_t>(i);
        } else {
            r << "g" << static_cast<std::uint32_t>((i - 3U) / 3U)
              << static_cast<std::uint32_t>((i - 3U) % 3U);
        }
        r.text[r.n] = '\0';
        return r;
    }

    /// The accelerometer part of a six-position result: offset (µg) and gain (ppm, the
    /// diagonal: all a six-position result has).
    void report_accel() {
        Reply r;
        r << "cal: accel offset ug";
        for (const std::int32_t v : state_.values.accel_offset) {
            r << " " << Signed{micro(v)};
        }
        r << " gain ppm";
        for (unsigned i = 0; i < 3U; ++i) {
            r << " " << Signed{micro(state_.values.accel_gain[i][i])};
        }
        output_.reply(r);
    }

    void report_gyro(const char* head) {
        Reply r;
        r << head;
        for (const std::int32_t v : state_.values.gyro_offset) {
            // mdps = rad/s * 180000 / pi: Q7.24 * 57295.78 / 2^24
            r << " "
              << Signed{static_cast<std::int32_t>(
                     mpu6050::round_div(static_cast<std::int64_t>(v) * 57296, 16777216))};
        }
        output_.reply(r);
    }

    Loop& loop_;
    Output& output_;
    std::conditional_t<kStorage, Flash*, NoState> flash_{};
    std::conditional_t<kModel, State, NoState> state_{};
};

} // namespace app
