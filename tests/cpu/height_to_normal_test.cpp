// Height maps to glTF normal maps: every texel against the documented formula,
// and the sign convention checked on a bump, byte for byte.

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>

#include "reflect/base/error.h"
#include "reflect/load/height_to_normal.h"

namespace {

using engine::HeightBorder;
using engine::Image;
using Rgb = std::array<int, 3>;

constexpr Rgb kFlat{128, 128, 255};

// A grey image: `heightByte` gives each texel's R = G = B.
Image greyImage(uint32_t width, uint32_t height, const std::function<uint8_t(uint32_t, uint32_t)>& heightByte) {
    Image image{"height", width, height, std::vector<uint8_t>(size_t(width) * height * 4, 255)};
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) image.rgba8[(size_t(y) * width + x) * 4 + c] = heightByte(x, y);
    return image;
}

Image bumpImage(uint32_t width, uint32_t height, uint32_t bumpX, uint32_t bumpY) {
    return greyImage(width, height, [=](uint32_t x, uint32_t y) { return x == bumpX && y == bumpY ? 255 : 0; });
}

// Some uneven heights, the same on every run.
uint8_t scrambledHeight(uint32_t x, uint32_t y) { return uint8_t((x * 73 + y * 151 + x * y * 29) % 256); }

Rgb texelAt(const Image& image, uint32_t x, uint32_t y) {
    const uint8_t* t = &image.rgba8[(size_t(y) * image.width + x) * 4];
    return {t[0], t[1], t[2]};
}

uint32_t next(uint32_t i, uint32_t size, HeightBorder border) {
    if (i + 1 < size) return i + 1;
    return border == HeightBorder::Wrap ? 0 : size - 1;
}

// The header's formula, written out independently in double precision.
Rgb expectedTexel(const Image& heights, uint32_t x, uint32_t y, double s, HeightBorder border) {
    auto B = [&](uint32_t px, uint32_t py) { return heights.rgba8[(size_t(py) * heights.width + px) * 4] / 255.0; };
    const double bu = B(next(x, heights.width, border), y) - B(x, y);
    const double bv = B(x, next(y, heights.height, border)) - B(x, y);
    const double n[3] = {-s * bu, s * bv, 1.0};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    Rgb bytes;
    for (int c = 0; c < 3; ++c) bytes[c] = int(std::lround((n[c] / length * 0.5 + 0.5) * 255.0));
    return bytes;
}

std::string describe(const Rgb& t) {
    std::ostringstream s;
    s << "(" << t[0] << ", " << t[1] << ", " << t[2] << ")";
    return s.str();
}

// Every texel within a byte of the formula, alpha opaque.
testing::AssertionResult matchesFormula(const Image& heights, const Image& normals, float s, HeightBorder border) {
    if (normals.width != heights.width || normals.height != heights.height ||
        normals.rgba8.size() != heights.rgba8.size())
        return testing::AssertionFailure() << "output is " << normals.width << "x" << normals.height;
    for (uint32_t y = 0; y < heights.height; ++y)
        for (uint32_t x = 0; x < heights.width; ++x) {
            const Rgb expected = expectedTexel(heights, x, y, s, border);
            const Rgb actual = texelAt(normals, x, y);
            const uint8_t alpha = normals.rgba8[(size_t(y) * normals.width + x) * 4 + 3];
            for (int c = 0; c < 3; ++c)
                if (std::abs(actual[c] - expected[c]) > 1 || alpha != 255)
                    return testing::AssertionFailure() << "texel (" << x << ", " << y << ") is " << describe(actual)
                                                       << " alpha " << int(alpha) << ", formula gives "
                                                       << describe(expected);
        }
    return testing::AssertionSuccess();
}

// Every texel flat except those listed.
void expectFlatExcept(const Image& normals, const std::vector<std::pair<std::array<uint32_t, 2>, Rgb>>& others) {
    for (uint32_t y = 0; y < normals.height; ++y)
        for (uint32_t x = 0; x < normals.width; ++x) {
            Rgb expected = kFlat;
            for (const auto& [where, bytes] : others)
                if (where[0] == x && where[1] == y) expected = bytes;
            EXPECT_EQ(texelAt(normals, x, y), expected) << "texel (" << x << ", " << y << ")";
        }
}

TEST(HeightToNormal, HorizontalRampMatchesFormulaAndWrapsAtTheLastColumn) {
    // B = x / 8 * (240 / 255): rising to the right, then falling back to 0 across the wrap.
    const Image ramp = greyImage(8, 3, [](uint32_t x, uint32_t) { return uint8_t(30 * x); });
    const Image normals = engine::heightToNormalMap(ramp, 2.0f, HeightBorder::Wrap);
    EXPECT_TRUE(matchesFormula(ramp, normals, 2.0f, HeightBorder::Wrap));
    for (uint32_t y = 0; y < 3; ++y) {
        // Uphill to the right: the normal leans left; the drop across the wrap leans it right.
        EXPECT_LT(texelAt(normals, 0, y)[0], 128);
        EXPECT_EQ(texelAt(normals, 0, y), texelAt(normals, 6, y));
        EXPECT_GT(texelAt(normals, 7, y)[0], 128);
        EXPECT_EQ(texelAt(normals, 7, y)[1], 128);
    }
}

TEST(HeightToNormal, HorizontalRampClampsToFlatAtTheLastColumn) {
    const Image ramp = greyImage(8, 3, [](uint32_t x, uint32_t) { return uint8_t(30 * x); });
    const Image normals = engine::heightToNormalMap(ramp, 2.0f, HeightBorder::Clamp);
    EXPECT_TRUE(matchesFormula(ramp, normals, 2.0f, HeightBorder::Clamp));
    for (uint32_t y = 0; y < 3; ++y) {
        EXPECT_LT(texelAt(normals, 6, y)[0], 128);
        EXPECT_EQ(texelAt(normals, 7, y), kFlat);
    }
}

TEST(HeightToNormal, VerticalRampMatchesFormulaAndWrapsAtTheLastRow) {
    // Rising down the image, so the surface faces the top of the image: green > 128.
    const Image ramp = greyImage(3, 8, [](uint32_t, uint32_t y) { return uint8_t(30 * y); });
    const Image normals = engine::heightToNormalMap(ramp, 2.0f, HeightBorder::Wrap);
    EXPECT_TRUE(matchesFormula(ramp, normals, 2.0f, HeightBorder::Wrap));
    for (uint32_t x = 0; x < 3; ++x) {
        EXPECT_GT(texelAt(normals, x, 0)[1], 128);
        EXPECT_EQ(texelAt(normals, x, 0)[0], 128);
        EXPECT_LT(texelAt(normals, x, 7)[1], 128);
    }
}

TEST(HeightToNormal, VerticalRampClampsToFlatAtTheLastRow) {
    const Image ramp = greyImage(3, 8, [](uint32_t, uint32_t y) { return uint8_t(30 * y); });
    const Image normals = engine::heightToNormalMap(ramp, 2.0f, HeightBorder::Clamp);
    EXPECT_TRUE(matchesFormula(ramp, normals, 2.0f, HeightBorder::Clamp));
    for (uint32_t x = 0; x < 3; ++x) {
        EXPECT_GT(texelAt(normals, x, 6)[1], 128);
        EXPECT_EQ(texelAt(normals, x, 7), kFlat);
    }
}

// With forward differences and strength 3, a bump of height 1 gives:
//   left of it:  B_u = +1          -> normalize(-3, 0, 1)  = (-0.949, 0, 0.316)     -> (7, 128, 168)
//   above it:    B_v = +1          -> normalize(0, +3, 1)  = (0, 0.949, 0.316)      -> (128, 248, 168)
//   the bump:    B_u = B_v = -1    -> normalize(3, -3, 1)  = (0.688, -0.688, 0.229) -> (215, 40, 157)
// and nothing else sees a slope (the texels right of and below the bump look
// further right and down, at black). No component falls near a rounding tie.
constexpr Rgb kLeftOfBump{7, 128, 168};
constexpr Rgb kAboveBump{128, 248, 168};
constexpr Rgb kOnBump{215, 40, 157};

TEST(HeightToNormal, BumpLeansLeftOnItsLeftAndImageUpAboveIt) {
    const Image normals = engine::heightToNormalMap(bumpImage(5, 5, 2, 2), 3.0f, HeightBorder::Wrap);
    expectFlatExcept(normals, {{{1, 2}, kLeftOfBump}, {{2, 1}, kAboveBump}, {{2, 2}, kOnBump}});
}

TEST(HeightToNormal, BumpInTheCornerWrapsToTheOppositeEdges) {
    const Image normals = engine::heightToNormalMap(bumpImage(4, 3, 0, 0), 3.0f, HeightBorder::Wrap);
    expectFlatExcept(normals, {{{3, 0}, kLeftOfBump}, {{0, 2}, kAboveBump}, {{0, 0}, kOnBump}});
}

TEST(HeightToNormal, BumpInTheCornerClampsWithoutWrapping) {
    const Image normals = engine::heightToNormalMap(bumpImage(4, 3, 0, 0), 3.0f, HeightBorder::Clamp);
    expectFlatExcept(normals, {{{0, 0}, kOnBump}});
}

TEST(HeightToNormal, BumpInTheFarCornerClampsToFlat) {
    // The bump's own neighbours to the right and below are itself under Clamp.
    const Image normals = engine::heightToNormalMap(bumpImage(4, 3, 3, 2), 3.0f, HeightBorder::Clamp);
    expectFlatExcept(normals, {{{2, 2}, kLeftOfBump}, {{3, 1}, kAboveBump}});
}

TEST(HeightToNormal, FlatInputGivesFlatNormals) {
    for (HeightBorder border : {HeightBorder::Wrap, HeightBorder::Clamp}) {
        const Image normals = engine::heightToNormalMap(greyImage(6, 4, [](uint32_t, uint32_t) { return 77; }), 5.0f, border);
        expectFlatExcept(normals, {});
    }
}

TEST(HeightToNormal, StrengthZeroGivesFlatNormals) {
    for (HeightBorder border : {HeightBorder::Wrap, HeightBorder::Clamp})
        expectFlatExcept(engine::heightToNormalMap(greyImage(7, 5, scrambledHeight), 0.0f, border), {});
}

TEST(HeightToNormal, NegativeStrengthTurnsTheBumpIntoADent) {
    const Image normals = engine::heightToNormalMap(bumpImage(5, 5, 2, 2), -3.0f, HeightBorder::Wrap);
    expectFlatExcept(normals, {{{1, 2}, {248, 128, 168}}, {{2, 1}, {128, 7, 168}}, {{2, 2}, {40, 215, 157}}});
}

TEST(HeightToNormal, OneTexelImageIsFlat) {
    for (HeightBorder border : {HeightBorder::Wrap, HeightBorder::Clamp}) {
        const Image normals = engine::heightToNormalMap(greyImage(1, 1, [](uint32_t, uint32_t) { return 200; }), 2.0f, border);
        ASSERT_EQ(normals.width, 1u);
        ASSERT_EQ(normals.height, 1u);
        EXPECT_EQ(normals.rgba8, (std::vector<uint8_t>{128, 128, 255, 255}));
    }
}

TEST(HeightToNormal, TinyAndOddSizesMatchFormula) {
    const std::array<std::array<uint32_t, 2>, 7> sizes{{{1, 2}, {2, 1}, {1, 7}, {7, 1}, {2, 2}, {3, 5}, {13, 11}}};
    for (const auto& [width, height] : sizes)
        for (HeightBorder border : {HeightBorder::Wrap, HeightBorder::Clamp}) {
            const Image heights = greyImage(width, height, scrambledHeight);
            EXPECT_TRUE(matchesFormula(heights, engine::heightToNormalMap(heights, 2.5f, border), 2.5f, border))
                << width << "x" << height << (border == HeightBorder::Wrap ? " wrap" : " clamp");
        }
}

TEST(HeightToNormal, EmptyImageGivesEmptyMap) {
    const Image normals = engine::heightToNormalMap(Image{"empty", 0, 0, {}}, 2.0f, HeightBorder::Wrap);
    EXPECT_EQ(normals.width, 0u);
    EXPECT_EQ(normals.height, 0u);
    EXPECT_TRUE(normals.rgba8.empty());
}

TEST(HeightToNormal, ReadsOnlyTheRedChannelAndWritesOpaqueAlpha) {
    Image heights = greyImage(6, 5, scrambledHeight);
    // Green, blue and alpha carry something else entirely; none of it may matter.
    for (size_t i = 0; i < heights.rgba8.size(); i += 4) {
        heights.rgba8[i + 1] = uint8_t(i * 7);
        heights.rgba8[i + 2] = uint8_t(255 - i);
        heights.rgba8[i + 3] = uint8_t(i % 3);
    }
    EXPECT_TRUE(matchesFormula(heights, engine::heightToNormalMap(heights, 2.0f, HeightBorder::Wrap), 2.0f,
                               HeightBorder::Wrap));
}

TEST(HeightToNormal, PixelCountThatDisagreesWithTheSizeIsAnError) {
    const Image broken{"broken.png", 4, 4, std::vector<uint8_t>(4 * 3 * 4, 0)};
    EXPECT_THROW(engine::heightToNormalMap(broken, 2.0f, HeightBorder::Wrap), engine::Error);
}

}  // namespace
