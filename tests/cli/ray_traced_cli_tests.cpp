// reflect-render --raytrace as a user runs it: an image of the scene with no
// Vulkan device, the same bytes for the same seed, and option mistakes as
// usage errors.

#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "reflect/image/image_io.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::quoted;

using test::readFile;

TEST(RayTracedCli, TracesTheDefaultSceneWithoutADeviceTheSameEachTime) {
    const fs::path dir = test::outputDir("ray_traced_cli");
    // No Vulkan driver at all: the reference needs none.
    const std::string common = " --raytrace --width 64 --height 36 --spp 2 --bounces 2";
    const test::ToolResult first =
        test::runTool("/usr/bin/env", "VK_DRIVER_FILES=/nonexistent.json " + quoted(REFLECT_RENDER_TOOL) + " -o " +
                                          quoted(dir / "a.png") + common);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_NE(first.out.find("64x36 ray traced, 2 sample(s) per pixel, 2 bounce(s), seed 1"), std::string::npos)
        << first.out;
    const engine::Pixels image = engine::readImage(dir / "a.png");
    EXPECT_EQ(image.width, 64u);
    EXPECT_EQ(image.height, 36u);
    const test::ToolResult again = test::runTool(REFLECT_RENDER_TOOL, "-o " + quoted(dir / "b.png") + common);
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_EQ(readFile(dir / "a.png"), readFile(dir / "b.png"));
}

TEST(RayTracedCli, OptionsItCannotHonourAreUsageErrors) {
    const fs::path dir = test::outputDir("ray_traced_cli_usage");
    for (const char* options : {"--raytrace --debug normal", "--raytrace --dump-probe x.png", "--spp 0", "--bounces -1",
                                "--raytrace --spp many"}) {
        const test::ToolResult r = test::runTool(REFLECT_RENDER_TOOL, "-o " + quoted(dir / "x.png") + " " + options);
        EXPECT_EQ(r.exitCode, 2) << options << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(dir / "x.png")) << options;
    }
}

}  // namespace
