#include "host_sim/lib/filter_registry.hpp"

#include "fusion/filter/classic.hpp"
#include "fusion/filter/robust.hpp"

namespace imu_sim {
namespace {

using fusion::Vec3;
using fusion::filter::SettingsError;

float to_float(double v) { return static_cast<float>(v); }
fusion::fixed::Q24 to_q(double v) { return fusion::fixed::Q24::from_double(v); }
double to_double(float v) { return static_cast<double>(v); }
double to_double(fusion::fixed::Q24 v) { return v.to_double(); }

template <class Filter>
class Adapter final : public AnyFilter {
    using T = typename Filter::Scalar;

  public:
    SettingsError configure(const typename Filter::Settings& s) { return filter_.configure(s); }

    bool update(const std::array<double, 3>& g, const std::array<double, 3>& a, double dt) override {
        return filter_.update(Vec3<T>{conv(g[0]), conv(g[1]), conv(g[2])},
                              Vec3<T>{conv(a[0]), conv(a[1]), conv(a[2])}, conv(dt)) !=
               fusion::filter::UpdateResult::rejected;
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

template <class Filter>
std::unique_ptr<AnyFilter> build(const FilterOptions& o, std::string& error) {
    typename Filter::Settings s;
    if (o.beta) {
        s.beta = static_cast<float>(*o.beta);
    }
    if constexpr (std::is_same_v<typename Filter::Settings, fusion::filter::RobustSettings>) {
        s.gyro_range_dps = static_cast<float>(o.gyro_range_dps);
    }
    auto f = std::make_unique<Adapter<Filter>>();
    const SettingsError e = f->configure(s);
    if (e != SettingsError::ok) {
        error = std::string("invalid filter settings: ") + fusion::filter::to_string(e);
        return nullptr;
    }
    return f;
}

} // namespace

std::optional<FilterKind> filter_from_name(const std::string& name) {
    for (FilterKind k : {FilterKind::classic, FilterKind::robust, FilterKind::classic_fixed,
                         FilterKind::robust_fixed}) {
        if (name == filter_name(k)) {
            return k;
        }
    }
    return std::nullopt;
}

const char* filter_name(FilterKind kind) {
    switch (kind) {
    case FilterKind::classic: return "classic";
    case FilterKind::robust: return "robust";
    case FilterKind::classic_fixed: return "classic-fixed";
    case FilterKind::robust_fixed: return "robust-fixed";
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
    case FilterKind::classic: return build<Classic<float>>(o, error);
    case FilterKind::robust: return build<Robust<float>>(o, error);
    case FilterKind::classic_fixed: return build<Classic<Q24>>(o, error);
    case FilterKind::robust_fixed: return build<Robust<Q24>>(o, error);
    }
    error = "unknown filter";
    return nullptr;
}

} // namespace imu_sim
