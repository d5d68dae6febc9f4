// Each filter update as one standalone, non-template function with C linkage, for code size,
// stack and instruction-count measurement on the Cortex-M targets (not part of any library):
//   arm-none-eabi-g++ -std=c++17 -Os -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
//     -ffreestanding -fno-exceptions -fno-rtti -ffp-contract=off -fno-math-errno -fstack-usage
//     -I. -c fusion/filter/standalone/updates.cpp -DFILTER_FLOAT      (and -DFILTER_FIXED on M3/M0)
// then arm-none-eabi-nm -C -S --size-sort updates.o and the updates.su file.
#include "fusion/filter/classic.hpp"
#include "fusion/filter/robust.hpp"

using fusion::Vec3;
using fusion::filter::Classic;
using fusion::filter::Robust;
using fusion::filter::UpdateResult;

#if defined(FILTER_FLOAT)
extern "C" UpdateResult filter_update_classic(Classic<float>& f, const Vec3<float>& g,
                                              const Vec3<float>& a, float dt) {
    return f.update(g, a, dt);
}
extern "C" UpdateResult filter_update_robust(Robust<float>& f, const Vec3<float>& g,
                                             const Vec3<float>& a, float dt) {
    return f.update(g, a, dt);
}
#endif
#if defined(FILTER_FIXED)
using fusion::fixed::Q24;
extern "C" UpdateResult filter_update_classic_fixed(Classic<Q24>& f, const Vec3<Q24>& g,
                                                    const Vec3<Q24>& a, Q24 dt) {
    return f.update(g, a, dt);
}
extern "C" UpdateResult filter_update_robust_fixed(Robust<Q24>& f, const Vec3<Q24>& g,
                                                   const Vec3<Q24>& a, Q24 dt) {
    return f.update(g, a, dt);
}
/// Compile-time settings: the coefficients are folded by the compiler, no float at run time.
constexpr Robust<Q24>::Coefficients ROBUST_FIXED_DEFAULTS =
    Robust<Q24>::coefficients(fusion::filter::RobustSettings{});
extern "C" void filter_init_robust_fixed(Robust<Q24>& f) {
    f = Robust<Q24>(ROBUST_FIXED_DEFAULTS);
}
#endif
