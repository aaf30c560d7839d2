// tests/math/test_crc32.cpp - q3d::crc32 against the standard check value and a bit-by-bit CRC-32,
// whole and in pieces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "q3d/crc32.hpp"
#include "q3d_seed.hpp"

namespace {

// The definition, one bit at a time (reflected, polynomial 0xEDB88320).
std::uint32_t crc32_bitwise(const std::vector<std::uint8_t>& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (std::uint8_t b : bytes) {
        crc ^= b;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

TEST(Crc32, CheckValue) {
    q3d::crc32 crc;
    crc.add("123456789", 9);
    EXPECT_EQ(crc.value(), 0xCBF43926u);
    EXPECT_EQ(q3d::crc32{}.value(), 0u);
}

TEST(Crc32, EqualsTheBitwiseDefinitionWholeAndInPieces) {
    std::mt19937 rng(q3d_test::seed("Crc32.EqualsTheBitwiseDefinitionWholeAndInPieces"));
    for (int round = 0; round < 200; ++round) {
        std::vector<std::uint8_t> bytes(rng() % 700);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
        q3d::crc32 whole, pieces;
        whole.add(bytes.data(), bytes.size());
        for (std::size_t at = 0; at < bytes.size();) {
            const std::size_t n = std::min<std::size_t>(rng() % 64, bytes.size() - at);
            pieces.add(bytes.data() + at, n);
            at += n;
        }
        ASSERT_EQ(whole.value(), crc32_bitwise(bytes)) << "round " << round;
        ASSERT_EQ(pieces.value(), whole.value()) << "round " << round;
    }
}

} // namespace
