// The firmware's atan2f (firmware/boards/common/compact_atan2f.hpp) against the C library's
// double-precision atan2 (the independent truth), in ulps of the float result, and against the
// special values of C99 Annex F.9.1.4.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "firmware/boards/common/compact_atan2f.hpp"

namespace {

using firmware::compact_atan2f;

/// |got - exact| in units of the spacing of floats at the exact value.
double ulps(float got, double exact) {
    const auto near = static_cast<float>(exact);
    const float up = std::nextafter(std::fabs(near), std::numeric_limits<float>::infinity());
    const double ulp = static_cast<double>(up) - std::fabs(static_cast<double>(near));
    return std::fabs(static_cast<double>(got) - exact) / ulp;
}

float from_bits(std::uint32_t bits) {
    float f = 0.0f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

TEST(CompactAtan2f, IsWithinThreeUlpOfTheExactValueOnRandomPairs) {
    const std::uint32_t seed = 20261213U;
    std::mt19937 rng{seed};
    // Uniform on the bit patterns of finite floats: every exponent, both signs.
    std::uniform_int_distribution<std::uint32_t> bits{0U, 0x7F7FFFFFU};
    std::uniform_real_distribution<float> unit{-1.0f, 1.0f};
    // Ratios just above tan(pi/8) and near 1, where the reduction by pi/4 is least accurate.
    std::uniform_real_distribution<float> band{0.40f, 0.52f};
    std::uniform_real_distribution<float> near_one{0.9f, 1.1f};
    double worst = 0.0;
    for (int i = 0; i < 1'000'000; ++i) {
        float y = 0.0f;
        float x = 0.0f;
        if (i % 4 == 0) { // quaternion-like components: the firmware's inputs
            y = unit(rng);
            x = unit(rng);
        } else if (i % 4 == 1) {
            x = unit(rng);
            y = x * ((i & 8) != 0 ? band(rng) : near_one(rng));
        } else {
            y = from_bits(bits(rng) | ((i & 2) != 0 ? 0x80000000U : 0U));
            x = from_bits(bits(rng) | ((i & 4) != 0 ? 0x80000000U : 0U));
        }
        const double exact = std::atan2(static_cast<double>(y), static_cast<double>(x));
        const double e = ulps(compact_atan2f(y, x), exact);
        worst = std::max(worst, e);
        ASSERT_LE(e, 3.0) << "seed " << seed << " y " << y << " x " << x;
    }
    EXPECT_GT(worst, 0.0) << "seed " << seed; // not the library itself
    std::printf("compact_atan2f: worst %.3f ulp over 1,000,000 pairs (seed %u)\n", worst, seed);
}

TEST(CompactAtan2f, IsExactAtTheAxesAndDiagonals) {
    constexpr float half_pi = 1.57079632679489661923f;
    constexpr float pi = 3.14159265358979323846f;
    constexpr float quarter_pi = 0.78539816339744830962f;
    for (const float r : {1e-30f, 0.5f, 1.0f, 3.0f, 1e30f}) {
        EXPECT_EQ(compact_atan2f(0.0f, r), 0.0f) << r;
        EXPECT_TRUE(std::signbit(compact_atan2f(-0.0f, r))) << r;
        EXPECT_EQ(compact_atan2f(r, 0.0f), half_pi) << r;
        EXPECT_EQ(compact_atan2f(-r, 0.0f), -half_pi) << r;
        EXPECT_EQ(compact_atan2f(0.0f, -r), pi) << r;
        EXPECT_EQ(compact_atan2f(-0.0f, -r), -pi) << r;
        EXPECT_EQ(compact_atan2f(r, r), quarter_pi) << r;
    }
}

TEST(CompactAtan2f, GivesTheAnnexFSpecialValues) {
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float pairs[][2] = {{0.0f, 0.0f}, {-0.0f, 0.0f}, {0.0f, -0.0f}, {-0.0f, -0.0f},
                              {inf, inf},   {-inf, inf},   {inf, -inf},   {-inf, -inf},
                              {1.0f, inf},  {-1.0f, inf},  {1.0f, -inf},  {-1.0f, -inf},
                              {inf, 1.0f},  {-inf, -1.0f}, {0.0f, inf},   {-0.0f, -inf}};
    for (const auto& p : pairs) {
        const float want = std::atan2(p[0], p[1]);
        const float got = compact_atan2f(p[0], p[1]);
        EXPECT_EQ(got, want) << p[0] << ", " << p[1];
        EXPECT_EQ(std::signbit(got), std::signbit(want)) << p[0] << ", " << p[1];
    }
    EXPECT_TRUE(std::isnan(compact_atan2f(nan, 1.0f)));
    EXPECT_TRUE(std::isnan(compact_atan2f(1.0f, nan)));
    EXPECT_TRUE(std::isnan(compact_atan2f(nan, nan)));
}

} // namespace
