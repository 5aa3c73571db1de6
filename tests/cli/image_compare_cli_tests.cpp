// Images against their references: reflect-compare's measures, heat map and
// exit status, and reflect-render --reference.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "reflect/image/image_io.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::quoted;

engine::Pixels grey(uint32_t size, uint8_t value) {
    engine::Pixels p;
    p.width = p.height = size;
    p.rgba.assign(size_t(size) * size * 4, value);
    for (size_t i = 3; i < p.rgba.size(); i += 4) p.rgba[i] = 255;
    return p;
}

TEST(ImageCompareCli, TheMeasuresAreThoseOfTheDifference) {
    const fs::path dir = test::outputDir("image_compare_cli");
    // 16 pixels, one of them 40 levels off in green: MAE 40 / 48, RMSE
    // sqrt(1600 / 48) = 5.77, PSNR 20 log10(255 / 5.77) = 32.9 dB, 1/16 over 8.
    engine::Pixels a = grey(4, 100);
    const engine::Pixels b = grey(4, 100);
    a.rgba[(2 * 4 + 1) * 4 + 1] = 140;
    engine::writeImage(dir / "a.png", a);
    engine::writeImage(dir / "b.png", b);
    const std::string images = quoted(dir / "a.png") + " " + quoted(dir / "b.png");
    const test::ToolResult within =
        test::runTool(REFLECT_COMPARE_TOOL, images + " --threshold 6 --heatmap " + quoted(dir / "heat.png"));
    EXPECT_EQ(within.exitCode, 0) << within.err;
    EXPECT_NE(within.out.find("MAE 0.83, RMSE 5.77, PSNR 32.9 dB, 6.25% of pixels over 8 (largest 40): within"),
              std::string::npos)
        << within.out;
    const engine::Pixels heat = engine::readImage(dir / "heat.png");
    ASSERT_EQ(heat.width, 4u);
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
            const uint8_t* p = heat.at(x, y);
            const int sum = p[0] + p[1] + p[2];
            if (x == 1 && y == 2)
                EXPECT_GT(sum, 100) << "the differing pixel";
            else
                EXPECT_EQ(sum, 0) << x << "," << y;
        }

    const test::ToolResult above = test::runTool(REFLECT_COMPARE_TOOL, images + " --threshold 5");
    EXPECT_EQ(above.exitCode, 1);
    EXPECT_NE(above.out.find("above the threshold"), std::string::npos) << above.out;

    engine::writeImage(dir / "small.png", grey(2, 100));
    const test::ToolResult sizes =
        test::runTool(REFLECT_COMPARE_TOOL, quoted(dir / "a.png") + " " + quoted(dir / "small.png"));
    EXPECT_EQ(sizes.exitCode, 1);
    EXPECT_NE(sizes.err.find("the images differ in size: 4x4 against the reference's 2x2"), std::string::npos)
        << sizes.err;
    EXPECT_EQ(test::runTool(REFLECT_COMPARE_TOOL, quoted(dir / "a.png")).exitCode, 2);
}

TEST(ImageCompareCli, ARegionIsComparedAloneAndCroppedSideBySide) {
    const fs::path dir = test::outputDir("image_compare_region_cli");
    // 8x8, one pixel at (6, 1) 40 levels off: inside the region 4,0,4,3 it
    // is one of 12 pixels; the region 0,4,4,4 holds no difference.
    engine::Pixels a = grey(8, 100);
    a.rgba[(1 * 8 + 6) * 4] = 140;
    engine::writeImage(dir / "a.png", a);
    engine::writeImage(dir / "b.png", grey(8, 100));
    const std::string images = quoted(dir / "a.png") + " " + quoted(dir / "b.png");
    const test::ToolResult inside = test::runTool(
        REFLECT_COMPARE_TOOL, images + " --region 4,0,4,3 --side-by-side " + quoted(dir / "crops.png"));
    EXPECT_EQ(inside.exitCode, 1) << inside.err;
    EXPECT_NE(inside.out.find("8.33% of pixels over 8 (largest 40)"), std::string::npos) << inside.out;
    // The image, the reference and the heat map, each 4x3, with gaps of 4.
    const engine::Pixels crops = engine::readImage(dir / "crops.png");
    EXPECT_EQ(crops.width, 3u * 4u + 2u * 4u);
    EXPECT_EQ(crops.height, 3u);
    EXPECT_EQ(crops.at(2, 1)[0], 140) << "the differing pixel, in the image's crop";
    EXPECT_EQ(crops.at(10, 1)[0], 100) << "the same pixel, in the reference's";
    EXPECT_EQ(crops.at(5, 1)[0], 0) << "the gap";

    const test::ToolResult outside = test::runTool(REFLECT_COMPARE_TOOL, images + " --region 0,4,4,4");
    EXPECT_EQ(outside.exitCode, 0) << outside.err;
    EXPECT_NE(outside.out.find("MAE 0.00"), std::string::npos) << outside.out;
    const test::ToolResult beyond = test::runTool(REFLECT_COMPARE_TOOL, images + " --region 6,6,4,4");
    EXPECT_EQ(beyond.exitCode, 1);
    EXPECT_NE(beyond.err.find("is not inside the 8x8 image"), std::string::npos) << beyond.err;
    EXPECT_EQ(test::runTool(REFLECT_COMPARE_TOOL, images + " --region 1,2,3").exitCode, 2);
    engine::writeImage(dir / "small.png", grey(4, 100));
    const test::ToolResult sizes =
        test::runTool(REFLECT_COMPARE_TOOL, quoted(dir / "a.png") + " " + quoted(dir / "small.png") + " --region 0,0,2,2");
    EXPECT_EQ(sizes.exitCode, 1);
    EXPECT_NE(sizes.err.find("the images differ in size"), std::string::npos) << sizes.err;
}

TEST(ImageCompareCli, RenderAgainstAReferenceExitsOneAboveItsThreshold) {
    const fs::path dir = test::outputDir("render_reference_cli");
    const std::string common = " --width 48 --height 32 --samples 1";
    ASSERT_EQ(test::runTool(REFLECT_RENDER_TOOL, "-o " + quoted(dir / "ref.png") + common).exitCode, 0);
    const test::ToolResult same = test::runTool(
        REFLECT_RENDER_TOOL, "-o " + quoted(dir / "same.png") + common + " --reference " + quoted(dir / "ref.png"));
    EXPECT_EQ(same.exitCode, 0) << same.err;
    EXPECT_NE(same.out.find("MAE 0.00, RMSE 0.00, PSNR inf dB"), std::string::npos) << same.out;

    const test::ToolResult brighter =
        test::runTool(REFLECT_RENDER_TOOL, "-o " + quoted(dir / "bright.png") + common + " --exposure 2 --reference " +
                                               quoted(dir / "ref.png") + " --reference-threshold 1");
    EXPECT_EQ(brighter.exitCode, 1);
    EXPECT_EQ(std::count(brighter.err.begin(), brighter.err.end(), '\n'), 1) << brighter.err;
    EXPECT_TRUE(fs::exists(dir / "bright.png"));
    EXPECT_TRUE(fs::exists(dir / "bright.diff.png"));

    const test::ToolResult missing = test::runTool(
        REFLECT_RENDER_TOOL, "-o " + quoted(dir / "x.png") + common + " --reference " + quoted(dir / "none.png"));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.err.find("does not exist"), std::string::npos) << missing.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

}  // namespace
