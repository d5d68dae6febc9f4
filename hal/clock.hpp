#pragma once
// Clock interface: monotonic microsecond time and bounded busy-wait delays. Implemented by the
// Cortex-M SysTick time base (hal/cortex_m/systick.hpp) and by the host's simulated clock
// (hal/host). Drivers are templates over the clock type; this trait states what one must offer.
#include <cstdint>
#include <type_traits>
#include <utility>

namespace hal {

template <class C, class = void> struct is_clock : std::false_type {};

/// A clock offers `uint64_t now_us()` (monotonic microseconds since start) and
/// `void delay_us(uint32_t)` (waits at least that long).
template <class C>
struct is_clock<C, std::void_t<decltype(std::declval<C&>().now_us()),
                               decltype(std::declval<C&>().delay_us(std::uint32_t{}))>>
    : std::is_same<decltype(std::declval<C&>().now_us()), std::uint64_t> {};

template <class C> inline constexpr bool is_clock_v = is_clock<C>::value;

} // namespace hal
