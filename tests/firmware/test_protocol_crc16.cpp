// CRC-16/CCITT-FALSE (firmware/protocol/crc16.hpp) against the catalogue check value and a
// bit-by-bit reference written from the catalogue's parameters (poly 0x1021, init 0xFFFF, no
// reflection, xorout 0): reveng.sourceforge.io/crc-catalogue, "CRC-16/IBM-3740".
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "firmware/protocol/crc16.hpp"

namespace {

std::uint16_t reference_crc(const std::vector<std::uint8_t>& data) {
    std::uint16_t crc = 0xFFFF;
    for (std::uint8_t byte : data) {
        std::uint32_t c = crc ^ (std::uint32_t{byte} << 8U);
        for (int bit = 0; bit < 8; ++bit) {
            c = (c & 0x8000U) != 0U ? ((c << 1U) ^ 0x1021U) : (c << 1U);
        }
        crc = static_cast<std::uint16_t>(c & 0xFFFFU);
    }
    return crc;
}

TEST(Crc16CcittFalse, GivesTheCatalogueCheckValueFor123456789) {
    const std::string check = "123456789";
    const std::vector<std::uint8_t> bytes(check.begin(), check.end());
    EXPECT_EQ(protocol::crc16_ccitt_false(bytes.data(), bytes.size()), 0x29B1U);
    static_assert(protocol::crc16_ccitt_false(nullptr, 0) == 0xFFFFU, "empty input keeps init");
}

TEST(Crc16CcittFalse, MatchesTheBitwiseReferenceOnRandomData) {
    const unsigned seed = 1234U;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng{seed};
    std::uniform_int_distribution<int> byte{0, 255};
    std::uniform_int_distribution<int> length{0, 300};
    for (int i = 0; i < 500; ++i) {
        std::vector<std::uint8_t> data(static_cast<std::size_t>(length(rng)));
        for (auto& b : data) {
            b = static_cast<std::uint8_t>(byte(rng));
        }
        ASSERT_EQ(protocol::crc16_ccitt_false(data.data(), data.size()), reference_crc(data));
    }
}

TEST(Crc16CcittFalse, HasZeroResidueWithTheCrcAppendedMostSignificantByteFirst) {
    std::vector<std::uint8_t> data = {0x11, 0x22, 0x33, 0x00, 0xFF};
    const std::uint16_t crc = protocol::crc16_ccitt_false(data.data(), data.size());
    data.push_back(static_cast<std::uint8_t>(crc >> 8));
    data.push_back(static_cast<std::uint8_t>(crc & 0xFFU));
    EXPECT_EQ(protocol::crc16_ccitt_false(data.data(), data.size()), 0U);
}

TEST(Crc16CcittFalse, ContinuesAcrossChunks) {
    const std::uint8_t a[] = {'1', '2', '3', '4'};
    const std::uint8_t b[] = {'5', '6', '7', '8', '9'};
    EXPECT_EQ(protocol::crc16_ccitt_false(b, 5, protocol::crc16_ccitt_false(a, 4)), 0x29B1U);
}

} // namespace
