#pragma once
// The board's calibration workflow behind the `cal` commands (docs/calibration.md, "On the
// board"): the calibration in use (drivers/mpu6050/sensor_calibration.hpp, applied by the sample
// loop before the filter), where it came from, the six-position session, and the record in the
// board's flash region (calibration_record.hpp).
//   cal [N]     gyro bias at rest (N samples) into the calibration in use; in an image without a
//               calibration model (the QEMU replay image) into the sensor's offset registers
//   cal six     start the six-position session; `cal stop` ends it
//   cal show    the calibration in use and its source
//   cal save    the record written to flash;  cal erase  the record erased (and none in use)
//   cal chip    the offsets moved into the sensor's own offset registers
//   cal KEY V   one value set (Q7.24; `imu-sim calibrate --board` prints the lines for a
//               calibration computed on the host, cross-axis terms and gyro gain included)
// `Flash` is a flash region (hal/flash.hpp) or NoFlash (no storage in the image).
#include <cstdint>
#include <type_traits>

#include "drivers/mpu6050/calibration.hpp"
#include "drivers/mpu6050/six_position.hpp"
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
    /// at these ranges; otherwise the reason, and nothing applied.
    void load() {
        if constexpr (kStorage && kModel) {
            if (flash_ == nullptr || state_.loaded) {
                return;
            }
            state_.loaded = true;
            const auto& cfg = loop_.sensor().config();
            const auto r = matching_record(load_record(*flash_), loop_.sensor().device().who_am_i,
                                           cfg.gyro_range, cfg.accel_range);
            if (r.ok()) {
                use(r.value().values, CalibrationSource::Flash);
                output_.message("calibration loaded from flash", "");
            } else {
                output_.message("calibration not applied: ", to_string(r.error()));
            }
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
            loop_.restart();
        }
        return ok;
    }

    /// `cal six`.
    bool six() {
        if constexpr (kModel) {
            const std::uint32_t per_second = 1'000'000U / loop_.period_us();
            state_.six = mpu6050::SixPosition{
                static_cast<std::uint16_t>(per_second > 2000U ? 2000U : per_second)};
            state_.six_active = true;
            output_.message("six-position: hold each face still for 2 s; missing:",
                            missing_text().text);
            return true;
        }
        return unavailable();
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

    /// A sample of the loop (board axes): the six-position session's input.
    void on_sample(const mpu6050::Sample& s) {
        if constexpr (kModel) {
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

    /// `cal KEY VALUE`: value `index` (record order) of the calibration in use.
    bool set(std::uint32_t index, const Decimal& value) {
        if constexpr (kModel) {
            mpu6050::CalibrationQ24 c = state_.values;
            detail::for_each_value(c, [&](std::size_t k, std::int32_t& v) {
                if (k == index) {
                    v = value.mantissa;
                }
            });
            use(c, CalibrationSource::Set);
            loop_.restart();
            output_.message("ok: calibration value set", "");
            return true;
        }
        (void)index;
        (void)value;
        return unavailable();
    }

    /// `cal show`.
    bool show() {
        if constexpr (kModel) {
            constexpr const char* kSources[4] = {"none", "flash", "measured", "set"};
            const auto& cfg = loop_.sensor().config();
            char hex[5];
            hex[protocol::format_hex(hex, loop_.sensor().device().who_am_i, 2)] = '\0';
            output_.reply(
                Reply{} << "cal: in use " << kSources[static_cast<unsigned>(state_.source)]
                        << ", sensor " << hex << ", +-"
                        << std::uint32_t(mpu6050::gyro_full_scale_dps(cfg.gyro_range)) << " dps, +-"
                        << std::uint32_t(mpu6050::accel_full_scale_g(cfg.accel_range)) << " g"
                        << (state_.six_active ? ", six-position running" : ""));
            report_accel();
            report_gyro("cal: gyro offset mdps");
            return true;
        }
        return unavailable();
    }

    /// `cal save`.
    bool save() {
        if constexpr (kStorage && kModel) {
            if (flash_ != nullptr) {
                CalibrationRecord r;
                r.who_am_i = loop_.sensor().device().who_am_i;
                r.gyro_range = loop_.sensor().config().gyro_range;
                r.accel_range = loop_.sensor().config().accel_range;
                r.values = state_.values;
                const hal::FlashStatus s = save_record(*flash_, r);
                loop_.restart(); // the erase stalled the core: the next dt is the nominal one
                return report_flash(s, "ok: calibration saved");
            }
        }
        return unavailable();
    }

    /// `cal erase`.
    bool erase() {
        if constexpr (kStorage && kModel) {
            if (flash_ != nullptr) {
                use(mpu6050::CalibrationQ24{}, CalibrationSource::None);
                loop_.filters().reset();
                loop_.restart();
                return report_flash(flash_->erase(), "ok: calibration erased, none in use");
            }
        }
        return unavailable();
    }

    /// `cal chip`: the offsets of the calibration in use into the sensor's own offset
    /// registers (the gyro's, at the same addresses on both families, and the accelerometer's,
    /// at its family's), and out of the calibration; the gains stay in it. The accelerometer
    /// registers step by 0.98 mg, so up to 0.49 mg of its offset is left uncorrected.
    bool chip() {
        if constexpr (kModel) {
            auto& sensor = loop_.sensor();
            const mpu6050::AxisRemap& remap = sensor.config().remap;
            const std::int16_t(&old)[3] = sensor.gyro_offsets();
            std::int16_t gyro[3] = {old[0], old[1], old[2]};
            std::int16_t accel[3] = {0, 0, 0};
            for (unsigned i = 0; i < 3U; ++i) {
                // Board axis i is chip axis source[i], negated or not.
                const unsigned c = remap.source[i] % 3U;
                const std::int64_t w = remap.negate[i] ? -std::int64_t{state_.values.gyro_offset[i]}
                                                       : std::int64_t{state_.values.gyro_offset[i]};
                const std::int64_t a = remap.negate[i]
                                           ? -std::int64_t{state_.values.accel_offset[i]}
                                           : std::int64_t{state_.values.accel_offset[i]};
                // rad/s Q7.24 -> gyro register units: -rate * 32.8 LSB per deg/s, i.e.
                // -raw / 8927.6; g Q7.24 -> +-16 g LSB: raw * 2048 / 2^24 = raw / 8192.
                gyro[c] = saturate16(old[c] + round_div(-w * 10, 89276));
                accel[c] = saturate16(round_div(a, 8192));
            }
            if (const auto s = sensor.adjust_accel_offsets(accel); !s.ok()) {
                output_.message("error: offset registers not written: ",
                                mpu6050::to_string(s.error().code));
                return false;
            }
            if (const auto s = sensor.set_gyro_offsets(gyro); !s.ok()) {
                output_.message("error: offset registers not written: ",
                                mpu6050::to_string(s.error().code));
                return false;
            }
            mpu6050::CalibrationQ24 c = state_.values;
            for (unsigned i = 0; i < 3U; ++i) {
                c.gyro_offset[i] = 0;
                c.accel_offset[i] = 0;
            }
            use(c, state_.source);
            loop_.filters().reset();
            loop_.restart();
            output_.message("ok: offsets in the sensor's registers, gains in the calibration", "");
            return true;
        }
        return unavailable();
    }

    [[nodiscard]] CalibrationSource source() const { return state_.source; }
    [[nodiscard]] const mpu6050::CalibrationQ24& values() const { return state_.values; }
    [[nodiscard]] bool six_running() const { return state_.six_active; }

  private:
    void use(const mpu6050::CalibrationQ24& c, CalibrationSource source) {
        state_.values = c;
        state_.source = c.is_identity() ? CalibrationSource::None : source;
        if constexpr (kModel) {
            loop_.set_calibration(Model::from_q24(c));
        }
    }

    bool unavailable() {
        output_.message("error: ", kStorage || kModel ? "calibration storage not in this build"
                                                      : "calibration not in this build");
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

    static std::int64_t round_div(std::int64_t num, std::int64_t den) {
        return (num + (num < 0 ? -den / 2 : den / 2)) / den;
    }
    static std::int16_t saturate16(std::int64_t v) {
        return static_cast<std::int16_t>(v > INT16_MAX ? INT16_MAX
                                                       : (v < INT16_MIN ? INT16_MIN : v));
    }

    /// Micro-units of a Q7.24 value (1e6 / 2^24 = 15625 / 262144).
    static std::int32_t micro(std::int32_t q24) {
        const std::int64_t p = static_cast<std::int64_t>(q24) * 15625;
        return static_cast<std::int32_t>((p + (p < 0 ? -131072 : 131072)) / 262144);
    }

    void report_accel() {
        Reply r;
        r << "cal: accel offset ug";
        for (const std::int32_t v : state_.values.accel_offset) {
            r << " " << Signed{micro(v)};
        }
        r << " gain ppm";
        for (const auto& row : state_.values.accel_gain) {
            for (const std::int32_t v : row) {
                r << " " << Signed{micro(v)};
            }
        }
        output_.reply(r);
    }

    void report_gyro(const char* head) {
        Reply r;
        r << head;
        for (const std::int32_t v : state_.values.gyro_offset) {
            // mdps = rad/s * 180000 / pi: Q7.24 * 57295.78 / 2^24
            const std::int64_t p = static_cast<std::int64_t>(v) * 57296;
            r << " " << Signed{static_cast<std::int32_t>((p + 8388608) >> 24)}; // round half up
        }
        output_.reply(r);
    }

    Loop& loop_;
    Output& output_;
    std::conditional_t<kStorage, Flash*, NoState> flash_{};
    std::conditional_t<kModel, State, NoState> state_{};
};

} // namespace app
