// The 32-bit-only integer maths that keeps 64-bit library division out of the firmware images:
// protocol::divmod_u64_u32 (bit-serial division), the rate dividers built on it and on 32-bit
// division, Decimal::to_milli, format_u64 above 2^32. Reference: the host's native 64-bit (and
// 128-bit) arithmetic on the same formulas, seeded random inputs plus the edge values.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include "firmware/app/command_number.hpp"
#include "firmware/protocol/divide.hpp"
#include "firmware/protocol/format.hpp"
#include "firmware/protocol/rate.hpp"

namespace {

constexpr unsigned kSeed = 4111u;

// 128-bit integers for the references (a GCC/Clang extension; __extension__ keeps -Wpedantic
// quiet).
__extension__ typedef unsigned __int128 U128;
__extension__ typedef __int128 I128;

/// Random 64-bit values spread over all magnitudes (a random bit length, then random bits).
std::uint64_t any_u64(std::mt19937_64& rng) {
    const unsigned bits = static_cast<unsigned>(rng() % 65U);
    return bits == 0U ? 0U : (bits == 64U ? rng() : rng() & ((std::uint64_t{1} << bits) - 1U));
}

TEST(DivMod64, MatchesNativeDivisionAtTheEdges) {
    const std::uint64_t ns[] = {0U,
                                1U,
                                9U,
                                10U,
                                0xFFFFFFFFU,
                                0x100000000U,
                                0x7FFFFFFFFFFFFFFFU,
                                0x8000000000000000U,
                                0xFFFFFFFFFFFFFFFFU};
    const std::uint32_t ds[] = {1U,          2U,          3U,          10U,
                                0x7FFFFFFFU, 0x80000000U, 0xFFFFFFFEU, 0xFFFFFFFFU};
    for (const std::uint64_t n : ns) {
        for (const std::uint32_t d : ds) {
            const protocol::DivMod64 r = protocol::divmod_u64_u32(n, d);
            EXPECT_EQ(r.quotient, n / d) << n << " / " << d;
            EXPECT_EQ(r.remainder, n % d) << n << " % " << d;
        }
    }
}

TEST(DivMod64, MatchesNativeDivisionOnRandomOperands) {
    std::mt19937_64 rng(kSeed);
    for (int i = 0; i < 200000; ++i) {
        const std::uint64_t n = any_u64(rng);
        const auto d = static_cast<std::uint32_t>(any_u64(rng) | 1U);
        const protocol::DivMod64 r = protocol::divmod_u64_u32(n, d);
        ASSERT_EQ(r.quotient, n / d) << n << " / " << d << " (seed " << kSeed << ")";
        ASSERT_EQ(r.remainder, n % d) << n << " % " << d << " (seed " << kSeed << ")";
    }
}

TEST(DivMod64, TreatsAZeroDivisorAsOneAndWorksAtCompileTime) {
    EXPECT_EQ(protocol::divmod_u64_u32(12345U, 0U).quotient, 12345U);
    static_assert(protocol::divmod_u64_u32(0xFFFFFFFFFFFFFFFFU, 10U).quotient ==
                  1844674407370955161U);
    static_assert(protocol::ceil_div_u64_u32(10U, 3U) == 4U);
    static_assert(protocol::ceil_div_u64_u32(9U, 3U) == 3U);
}

/// The former all-64-bit formulas of rate.hpp, with 128-bit products so they cannot wrap.
std::uint32_t min_divider_reference(std::uint32_t period_us, std::uint32_t baud,
                                    std::uint32_t bytes) {
    const U128 need = static_cast<U128>(10U) * bytes * 1000000U;
    const U128 have =
        static_cast<U128>(baud == 0U ? 1U : baud) * (period_us == 0U ? 1U : period_us);
    const U128 n = (need + have - 1U) / have;
    return n > 0xFFFFFFFFU ? 0xFFFFFFFFU : (n < 1U ? 1U : static_cast<std::uint32_t>(n));
}

std::uint32_t divider_for_rate_reference(std::uint32_t period_us, std::uint64_t output_mhz) {
    const U128 denom =
        static_cast<U128>(period_us == 0U ? 1U : period_us) * (output_mhz == 0U ? 1U : output_mhz);
    const U128 n = (2000000000U / denom + 1U) / 2U;
    return n > 0xFFFFFFFFU ? 0xFFFFFFFFU : (n < 1U ? 1U : static_cast<std::uint32_t>(n));
}

TEST(RateMaths, MinDividerEqualsTheExactCeilingForAllMagnitudes) {
    std::mt19937_64 rng(kSeed);
    for (int i = 0; i < 100000; ++i) {
        const auto period = static_cast<std::uint32_t>(any_u64(rng));
        const auto baud = static_cast<std::uint32_t>(any_u64(rng));
        const auto bytes = static_cast<std::uint32_t>(any_u64(rng));
        ASSERT_EQ(protocol::min_divider(period, baud, bytes),
                  min_divider_reference(period, baud, bytes))
            << period << " us, " << baud << " baud, " << bytes << " bytes (seed " << kSeed << ")";
    }
    // Realistic: every period of the sensor's rates, the common bauds, every frame size.
    for (std::uint32_t period = 125; period <= 256000; period = period * 3U / 2U + 1U) {
        for (const std::uint32_t baud : {9600U, 57600U, 115200U, 230400U, 921600U}) {
            for (std::uint32_t bytes = 0; bytes <= 120U; ++bytes) {
                ASSERT_EQ(protocol::min_divider(period, baud, bytes),
                          min_divider_reference(period, baud, bytes));
            }
        }
    }
}

TEST(RateMaths, DividerForRateEqualsTheRoundedQuotientForAllMagnitudes) {
    std::mt19937_64 rng(kSeed);
    for (int i = 0; i < 100000; ++i) {
        const auto period = static_cast<std::uint32_t>(any_u64(rng));
        const std::uint64_t mhz = any_u64(rng);
        ASSERT_EQ(protocol::divider_for_rate(period, mhz), divider_for_rate_reference(period, mhz))
            << period << " us, " << mhz << " mHz (seed " << kSeed << ")";
    }
    // At the rounding edge: 1e9 / (period * mHz) = k + 0.5 exactly rounds up.
    EXPECT_EQ(protocol::divider_for_rate(1, 400000000U), 3U);  // 2.5
    EXPECT_EQ(protocol::divider_for_rate(1, 2000000000U), 1U); // 0.5 rounds up to 1
    EXPECT_EQ(protocol::divider_for_rate(1, 2000000001U), 1U); // below 0.5: raised to 1
    EXPECT_EQ(protocol::divider_for_rate(1, 1U), 1000000000U);
}

TEST(RateMaths, MaxFramesPerSecondEqualsTheExactQuotient) {
    std::mt19937_64 rng(kSeed);
    for (int i = 0; i < 100000; ++i) {
        const auto baud = static_cast<std::uint32_t>(any_u64(rng));
        const auto bytes = static_cast<std::uint32_t>(any_u64(rng));
        const std::uint64_t bits = std::uint64_t{10} * (bytes == 0U ? 1U : bytes);
        ASSERT_EQ(protocol::max_frames_per_second(baud, bytes), baud / bits)
            << baud << " baud, " << bytes << " bytes (seed " << kSeed << ")";
    }
}

/// to_milli in 64-bit arithmetic: mantissa * 10^(3 - d), or mantissa / 10^(d - 3) rounded half
/// away from zero.
std::int64_t to_milli_reference(std::int32_t mantissa, unsigned decimals) {
    if (decimals <= 3U) {
        std::int64_t v = mantissa;
        for (unsigned i = decimals; i < 3U; ++i) {
            v *= 10;
        }
        return v;
    }
    I128 div = 1;
    for (unsigned i = 3U; i < decimals; ++i) {
        div *= 10;
    }
    const I128 v = mantissa;
    return static_cast<std::int64_t>(v >= 0 ? (v + div / 2) / div : -((-v + div / 2) / div));
}

TEST(DecimalToMilli, EqualsTheRoundedSixtyFourBitValueForEveryDecimalCount) {
    std::mt19937_64 rng(kSeed);
    const std::int32_t edges[] = {0,   1,    -1,        5,          -5,         499,
                                  500, -500, 999999999, -999999999, 2147483647, -2147483647 - 1};
    for (unsigned decimals = 0; decimals <= 20U; ++decimals) {
        for (const std::int32_t m : edges) {
            const app::Decimal d{m, static_cast<std::uint8_t>(decimals)};
            EXPECT_EQ(d.to_milli(), to_milli_reference(m, decimals)) << m << "e-" << decimals;
        }
        for (int i = 0; i < 2000; ++i) {
            const auto m = static_cast<std::int32_t>(static_cast<std::uint32_t>(rng()));
            const app::Decimal d{m, static_cast<std::uint8_t>(decimals)};
            ASSERT_EQ(d.to_milli(), to_milli_reference(m, decimals))
                << m << "e-" << decimals << " (seed " << kSeed << ")";
        }
    }
    EXPECT_EQ((app::Decimal{12345, 4}.to_milli()), 1235);   // 1.2345 -> 1234.5 -> 1235
    EXPECT_EQ((app::Decimal{-12345, 4}.to_milli()), -1235); // half away from zero
}

TEST(FormatU64, WritesEveryMagnitudeLikeTheStandardLibrary) {
    std::mt19937_64 rng(kSeed);
    char buf[protocol::kMaxDecDigits] = {};
    for (int i = 0; i < 20000; ++i) {
        const std::uint64_t v = any_u64(rng);
        ASSERT_EQ(std::string(buf, protocol::format_u64(buf, v)), std::to_string(v))
            << "(seed " << kSeed << ")";
    }
}

} // namespace
