#pragma once
// Byte sink / source interface for UARTs. The polled STM32 USART (hal/stm32/usart.hpp) and the
// host's in-memory and stdout sinks implement it. Writing is blocking with a bounded wait per
// byte; reading never blocks.
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace hal {

template <class U, class = void> struct is_byte_sink : std::false_type {};

/// A byte sink offers `void write(const uint8_t* data, size_t n)`.
template <class U>
struct is_byte_sink<U, std::void_t<decltype(std::declval<U&>().write(
                           std::declval<const std::uint8_t*>(), std::size_t{}))>> : std::true_type {
};

template <class U> inline constexpr bool is_byte_sink_v = is_byte_sink<U>::value;

template <class U, class = void> struct is_byte_source : std::false_type {};

/// A byte source offers `bool read(uint8_t& byte)`: true and the byte when one was waiting.
template <class U>
struct is_byte_source<U,
                      std::void_t<decltype(std::declval<U&>().read(std::declval<std::uint8_t&>()))>>
    : std::true_type {};

template <class U> inline constexpr bool is_byte_source_v = is_byte_source<U>::value;

} // namespace hal
