#include "host_sim/lib/filter_registry.hpp"

#include <optional>

#include "fusion/filter/classic.hpp"
#include "fusion/filter/robust.hpp"
#include "host_sim/lib/cli.hpp"

namespace imu_sim {
namespace {

using fusion::Vec3;
using fusion::filter::SettingsError;

float to_float(double v) {
    return static_cast<float>(v);
}
fusion::fixed::Q24 to_q(double v) {
    return fusion::fixed::Q24::from_double(v);
}
double to_double(float v) {
    return static_cast<double>(v);
}
double to_double(fusion::fixed::Q24 v) {
    return v.to_double();
}

template <class Filter> class Adapter final : public AnyFilter {
    using T = typename Filter::Scalar;

  public:
    SettingsError configure(const typename Filter::Settings& s) { return filter_.configure(s); }

    bool update(const std::array<double, 3>& g, const std::array<double, 3>& a,
                double dt) override {
        return filter_.update(Vec3<T>{conv(g[0]), conv(g[1]), conv(g[2])},
                              Vec3<T>{conv(a[0]), conv(a[1]), conv(a[2])},
                              conv(dt)) != fusion::filter::UpdateResult::Rejected;
    }
    std::array<double, 4> quaternion() const override {
        const auto& q = filter_.quaternion();
        return {to_double(q.w), to_double(q.x), to_double(q.y), to_double(q.z)};
    }
    std::array<double, 3> bias_rad_s() const override {
        const auto b = filter_.bias();
        return {to_double(b.x), to_double(b.y), to_double(b.z)};
    }
    std::uint32_t rejected_count() const override { return filter_.rejected_count(); }

  private:
    static T conv(double v) {
        if constexpr (std::is_same_v<T, float>) {
            return to_float(v);
        } else {
            return to_q(v);
        }
    }
    Filter filter_;
};

struct Field {
    const char* name;
    float* value;
    bool* flag;
};

std::vector<Field> fields(fusion::filter::ClassicSettings& s) {
    return {{"beta", &s.beta, nullptr},
            {"init_from_accel", nullptr, &s.init_from_accel},
            {"max_dt_s", &s.max_dt_s, nullptr}};
}

std::vector<Field> fields(fusion::filter::RobustSettings& s) {
    return {{"beta", &s.beta, nullptr},
            {"init_from_accel", nullptr, &s.init_from_accel},
            {"max_dt_s", &s.max_dt_s, nullptr},
            {"accel_tau_s", &s.accel_tau_s, nullptr},
            {"accel_butterworth", nullptr, &s.accel_butterworth},
            {"accel_rotation_rad", &s.accel_rotation_rad, nullptr},
            {"startup_gain", &s.startup_gain, nullptr},
            {"startup_time_s", &s.startup_time_s, nullptr},
            {"zeta", &s.zeta, nullptr},
            {"rest_bias", nullptr, &s.rest_bias},
            {"rest_gyro_dev_dps", &s.rest_gyro_dev_dps, nullptr},
            {"rest_gyro_max_dps", &s.rest_gyro_max_dps, nullptr},
            {"rest_accel_g", &s.rest_accel_g, nullptr},
            {"rest_time_s", &s.rest_time_s, nullptr},
            {"rest_lpf_tau_s", &s.rest_lpf_tau_s, nullptr},
            {"rest_bias_tau_s", &s.rest_bias_tau_s, nullptr},
            {"accel_reject_g", &s.accel_reject_g, nullptr},
            {"gyro_range_dps", &s.gyro_range_dps, nullptr},
            {"recovery_time_s", &s.recovery_time_s, nullptr}};
}

template <class Settings>
bool apply_overrides(Settings& s, const FilterOptions& o, std::string& error) {
    auto table = fields(s);
    for (const auto& [name, value] : o.set) {
        bool found = false;
        for (const Field& f : table) {
            if (name == f.name) {
                found = true;
                if (f.value != nullptr) {
                    *f.value = static_cast<float>(value);
                } else {
                    *f.flag = value > 0.5;
                }
            }
        }
        if (!found) {
            error = "unknown setting '" + name + "' for this filter (expected one of:";
            for (const Field& f : table) {
                error += std::string(" ") + f.name;
            }
            error += ")";
            return false;
        }
    }
    return true;
}

template <class Filter>
std::unique_ptr<AnyFilter> build(const FilterOptions& o, std::string& error) {
    typename Filter::Settings s;
    if (o.beta) {
        const std::optional<float> beta = cli::to_float(*o.beta);
        if (!beta) {
            error = "beta " + std::to_string(*o.beta) + " is out of the float range";
            return nullptr;
        }
        s.beta = *beta;
    }
    if constexpr (std::is_same_v<typename Filter::Settings, fusion::filter::RobustSettings>) {
        s.gyro_range_dps = static_cast<float>(o.gyro_range_dps);
    }
    if (!apply_overrides(s, o, error)) {
        return nullptr;
    }
    auto f = std::make_unique<Adapter<Filter>>();
    const SettingsError e = f->configure(s);
    if (e != SettingsError::Ok) {
        error = std::string("invalid filter settings: ") + fusion::filter::to_string(e);
        return nullptr;
    }
    return f;
}

} // namespace

bool parse_settings_overrides(const std::string& text, FilterOptions& options, std::string& error) {
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t comma = text.find(',', start);
        if (comma == std::string::npos) {
            comma = text.size();
        }
        const std::string item = text.substr(start, comma - start);
        const std::size_t eq = item.find('=');
        const auto value = eq == std::string::npos
                               ? std::nullopt
                               : imu_sim::cli::parse_double(item.substr(eq + 1));
        if (eq == 0 || !value) {
            error = "--set expects name=value[,name=value...], got '" + item + "'";
            return false;
        }
        options.set.emplace_back(item.substr(0, eq), *value);
        start = comma + 1;
    }
    return true;
}

std::optional<FilterKind> filter_from_name(const std::string& name) {
    for (FilterKind k : {FilterKind::Classic, FilterKind::Robust, FilterKind::ClassicFixed,
                         FilterKind::RobustFixed}) {
        if (name == filter_name(k)) {
            return k;
        }
    }
    return std::nullopt;
}

const char* filter_name(FilterKind kind) {
    switch (kind) {
    case FilterKind::Classic: return "classic";
    case FilterKind::Robust: return "robust";
    case FilterKind::ClassicFixed: return "classic-fixed";
    case FilterKind::RobustFixed: return "robust-fixed";
    }
    return "?";
}

std::vector<std::string> filter_names() {
    return {"robust", "classic", "classic-fixed", "robust-fixed"};
}

std::unique_ptr<AnyFilter> make_filter(const FilterOptions& o, std::string& error) {
    using fusion::filter::Classic;
    using fusion::filter::Robust;
    using fusion::fixed::Q24;
    switch (o.kind) {
    case FilterKind::Classic: return build<Classic<float>>(o, error);
    case FilterKind::Robust: return build<Robust<float>>(o, error);
    case FilterKind::ClassicFixed: return build<Classic<Q24>>(o, error);
    case FilterKind::RobustFixed: return build<Robust<Q24>>(o, error);
    }
    error = "unknown filter";
    return nullptr;
}

} // namespace imu_sim
