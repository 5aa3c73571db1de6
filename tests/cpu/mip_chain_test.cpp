// Mip chains built on the CPU: layout, and box filtering in the right space.

#include <algorithm>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "reflect/image/mip_chain.h"

namespace {

TEST(MipChain, LayoutHalvesDownToOneTexel) {
    auto levels = engine::mipLayout(8, 2);
    ASSERT_EQ(levels.size(), 4u);  // 8x2, 4x1, 2x1, 1x1
    EXPECT_EQ(levels[1].width, 4u);
    EXPECT_EQ(levels[1].height, 1u);
    EXPECT_EQ(levels[3].width, 1u);
    EXPECT_EQ(levels[2].offset, size_t(8 * 2 + 4 * 1) * 4);
    EXPECT_EQ(engine::mipChainBytes(levels), size_t(16 + 4 + 2 + 1) * 4);
}

TEST(MipChain, SrgbTexelsAverageInLinearLightAndDataTexelsAsNumbers) {
    // A 2x2 checker of black and white: its average is linear 0.5, which is
    // sRGB byte 188 (not 128, which averaging the bytes would give).
    const uint8_t checker[16] = {0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 255};
    auto levels = engine::mipLayout(2, 2);
    std::vector<uint8_t> chain(engine::mipChainBytes(levels));
    engine::writeMipChain(checker, true, levels, chain.data());
    const uint8_t* top = chain.data() + levels[1].offset;
    EXPECT_EQ(top[0], 188);
    EXPECT_EQ(top[3], 255);  // alpha is averaged as is
    engine::writeMipChain(checker, false, levels, chain.data());
    EXPECT_EQ(top[0], 128);
    EXPECT_EQ(std::vector<uint8_t>(chain.begin(), chain.begin() + 16), std::vector<uint8_t>(checker, checker + 16));
}

TEST(MipChain, OddSizesKeepEveryLevelInsideTheImage) {
    // 3x1: the next level is 1x1 from the first two texels (as a 2:1 blit).
    const uint8_t row[12] = {10, 20, 30, 40, 50, 60, 70, 80, 250, 250, 250, 250};
    auto levels = engine::mipLayout(3, 1);
    ASSERT_EQ(levels.size(), 2u);
    std::vector<uint8_t> chain(engine::mipChainBytes(levels));
    engine::writeMipChain(row, false, levels, chain.data());
    EXPECT_EQ(chain[levels[1].offset + 0], 30);
    EXPECT_EQ(chain[levels[1].offset + 3], 60);
}

TEST(MipChain, TailAloneIsTheChainBelowLevelZero) {
    // What an upload stages level 0 and the tail separately relies on: the
    // tail built from the pixels is byte for byte the chain's.
    const uint32_t width = 37, height = 21;
    std::vector<uint8_t> pixels(size_t(width) * height * 4);
    uint32_t state = 12345;
    for (uint8_t& byte : pixels) byte = uint8_t((state = state * 1664525u + 1013904223u) >> 24);
    const auto levels = engine::mipLayout(width, height);
    for (bool srgb : {false, true}) {
        std::vector<uint8_t> chain(engine::mipChainBytes(levels));
        engine::writeMipChain(pixels.data(), srgb, levels, chain.data());
        std::vector<uint8_t> tail(engine::mipTailBytes(levels));
        ASSERT_EQ(tail.size(), chain.size() - pixels.size());
        engine::writeMipTail(pixels.data(), srgb, levels, tail.data());
        EXPECT_TRUE(std::equal(tail.begin(), tail.end(), chain.begin() + long(levels[1].offset))) << "srgb " << srgb;
    }
    EXPECT_EQ(engine::mipTailBytes(engine::mipLayout(1, 1)), 0u);
}

}  // namespace
