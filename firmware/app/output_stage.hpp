#pragma once
// The output stage of the application: what goes out on the UART and how often. It holds the
// output mode, the divider (every N-th sample, raised when the link cannot carry the rate asked
// for), the Euler columns of text mode, and encodes through the protocol's one entry point
// (firmware/protocol/output.hpp): samples, and the replies to commands.
#include <cstddef>
#include <cstdint>

#include "firmware/app/app_settings.hpp"
#include "firmware/protocol/euler_columns.hpp"
#include "firmware/protocol/format.hpp"
#include "firmware/protocol/output.hpp"
#include "firmware/protocol/rate.hpp"
#include "fusion/euler.hpp"
#include "hal/uart.hpp"

namespace app {

/// A signed number for a Reply (a plain int would be ambiguous with the unsigned one).
struct Signed {
    std::int32_t value;
};

/// A reply put together from text and numbers, sent as one message (text beyond the buffer is
/// dropped; the encoders bound it again).
struct Reply {
    char text[96];
    std::size_t n = 0;
    Reply& operator<<(const char* s) {
        for (; *s != '\0' && n < sizeof text; ++s) {
            text[n++] = *s;
        }
        return *this;
    }
    Reply& operator<<(std::uint32_t v) {
        char digits[protocol::kMaxDecDigits];
        const std::size_t k = protocol::format_u64(digits, v);
        for (std::size_t i = 0; i < k && n < sizeof text; ++i) {
            text[n++] = digits[i];
        }
        return *this;
    }
    Reply& operator<<(Signed v) {
        if (v.value < 0) {
            *this << "-";
        }
        const std::uint32_t magnitude = v.value < 0 ? 0U - static_cast<std::uint32_t>(v.value)
                                                    : static_cast<std::uint32_t>(v.value);
        return *this << magnitude;
    }
};

template <class Uart> class OutputStage {
    static_assert(hal::is_byte_sink_v<Uart>, "Uart must be a byte sink (hal/uart.hpp)");

  public:
    /// `period_us`: the sensor's sample period, for the rate the link must carry.
    OutputStage(Uart& uart, const AppSettings& settings, std::uint32_t period_us)
        : uart_{uart}, mode_{settings.mode}, baud_{settings.baud}, text_{settings.text},
          announce_{settings.announce}, period_us_{period_us}, values_enabled_{
                                                                   settings.sensor_values} {
        set_divider(settings.divider);
    }

    /// Counts a sample; true on every divider-th one (the one to send).
    bool due() {
        if (++since_output_ >= divider_) {
            since_output_ = 0;
            return true;
        }
        return false;
    }

    /// Sends a sample in the current mode (text: with the Euler columns when they are on; the
    /// sensor values when they are on, given by `values`, called only then).
    template <class Values> void send(const protocol::Sample& sample, Values&& values) {
        std::uint8_t bytes[protocol::kMaxOutputBytes];
        protocol::EulerDeg euler{};
        if (euler_enabled_ && mode_ == protocol::OutputMode::Text) {
            euler = protocol::euler_columns(sample, euler_sequence_, euler_convention_);
        }
        protocol::SensorValues v;
        if (values_enabled_) {
            v = values();
        }
        const std::size_t n =
            protocol::encode_output(mode_, sample, text_, euler_enabled_ ? &euler : nullptr, bytes,
                                    values_enabled_ ? &v : nullptr);
        uart_.write(bytes, n);
        ++outputs_;
    }

    /// Sends a reply or status text (when the settings announce).
    void reply(const Reply& r) {
        if (!announce_) {
            return;
        }
        std::uint8_t bytes[protocol::kMaxOutputBytes];
        const std::size_t n = protocol::encode_message(mode_, r.text, r.n, bytes);
        uart_.write(bytes, n);
    }
    void message(const char* a, const char* b) { reply(Reply{} << a << b); }

    void set_mode(protocol::OutputMode mode) {
        mode_ = mode;
        set_divider(requested_divider_);
    }
    /// Every N-th sample (0 is taken as 1), raised to the least the link can carry.
    void set_divider(std::uint32_t requested) {
        requested_divider_ = requested == 0U ? 1U : requested;
        divider_ = protocol::choose_divider(
            requested_divider_, period_us_, baud_,
            protocol::bytes_per_sample(mode_, text_, euler_enabled_, values_enabled_));
    }
    /// The divider nearest an output rate in millihertz.
    void set_rate_mhz(std::uint64_t rate_mhz) {
        set_divider(protocol::divider_for_rate(period_us_, rate_mhz));
    }
    void set_euler(bool enabled, fusion::EulerSequence sequence,
                   fusion::EulerConvention convention) {
        euler_enabled_ = enabled;
        euler_sequence_ = sequence;
        euler_convention_ = convention;
        set_divider(requested_divider_);
    }

    /// The sensor values with every sample (a type 3 frame, or the value columns).
    void set_values(bool enabled) {
        values_enabled_ = enabled;
        set_divider(requested_divider_);
    }

    [[nodiscard]] protocol::OutputMode mode() const { return mode_; }
    [[nodiscard]] bool values() const { return values_enabled_; }
    [[nodiscard]] std::uint32_t divider() const { return divider_; }
    [[nodiscard]] std::uint32_t outputs() const { return outputs_; }

  private:
    Uart& uart_;
    protocol::OutputMode mode_;
    std::uint32_t baud_;
    protocol::TextOptions text_;
    bool announce_;
    std::uint32_t period_us_;
    std::uint32_t divider_ = 1;
    std::uint32_t requested_divider_ = 1;
    std::uint32_t since_output_ = 0;
    std::uint32_t outputs_ = 0;
    bool euler_enabled_ = false;
    bool values_enabled_ = false;
    fusion::EulerSequence euler_sequence_ = fusion::EulerSequence::ZYX;
    fusion::EulerConvention euler_convention_ = fusion::EulerConvention::Intrinsic;
};

} // namespace app
