// The normalmap tool as a user meets it: the file it writes, exit codes, messages.

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "reflect/image/image_io.h"
#include "reflect/load/height_to_normal.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

test::ToolResult normalmap(const std::string& arguments) { return test::runTool(REFLECT_NORMALMAP_TOOL, arguments); }

size_t lineCount(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

using test::quoted;

// A grey PNG, 6x5, black but for one white texel in the top-left corner.
fs::path writeCornerBump(const fs::path& dir) {
    engine::Pixels pixels{6, 5, std::vector<uint8_t>(6 * 5 * 4, 0)};
    std::fill_n(pixels.rgba.begin(), 3, uint8_t(255));
    const fs::path path = dir / "height.png";
    engine::writeImage(path, pixels);
    return path;
}

engine::Image asImage(engine::Pixels pixels) { return {"", pixels.width, pixels.height, std::move(pixels.rgba)}; }

TEST(NormalmapCli, HelpExitsZero) {
    auto help = normalmap("--help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_EQ(help.out.rfind("usage: reflect-normalmap", 0), 0u) << help.out;
    EXPECT_TRUE(help.err.empty()) << help.err;
}

TEST(NormalmapCli, DefaultsAreStrengthTwoAndWrap) {
    const fs::path dir = test::outputDir("normalmap_defaults");
    const fs::path height = writeCornerBump(dir);
    const fs::path out = dir / "normal.png";
    auto result = normalmap(quoted(height) + " -o " + quoted(out));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(result.err.empty()) << result.err;
    const engine::Image expected = engine::heightToNormalMap(asImage(engine::readImage(height)), 2.0f,
                                                             engine::HeightBorder::Wrap);
    EXPECT_EQ(engine::readImage(out).rgba, expected.rgba8);
    // The wrap shows: the last column, left of the bump across the border, leans left.
    EXPECT_LT(engine::readImage(out).at(5, 0)[0], 128);
    // Only the input and the output: no temporary file is left beside them.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
}

TEST(NormalmapCli, StrengthAndClampAreApplied) {
    const fs::path dir = test::outputDir("normalmap_options");
    const fs::path height = writeCornerBump(dir);
    const fs::path out = dir / "normal.png";
    auto result = normalmap(quoted(height) + " --clamp --strength 3 -o " + quoted(out));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const engine::Pixels normals = engine::readImage(out);
    ASSERT_EQ(normals.width, 6u);
    ASSERT_EQ(normals.height, 5u);
    // The bump texel at strength 3 (see the library's tests), and no wrap to the last column.
    EXPECT_EQ(std::vector<uint8_t>(normals.at(0, 0), normals.at(0, 0) + 4), (std::vector<uint8_t>{215, 40, 157, 255}));
    EXPECT_EQ(std::vector<uint8_t>(normals.at(5, 0), normals.at(5, 0) + 4), (std::vector<uint8_t>{128, 128, 255, 255}));
}

TEST(NormalmapCli, UnreadableInputOrUnwritableOutputExitsOneWithOneLine) {
    const fs::path dir = test::outputDir("normalmap_errors");
    const fs::path height = writeCornerBump(dir);
    for (const std::string& args : {quoted(dir / "missing.png") + " -o " + quoted(dir / "a.png"),
                                    quoted(height) + " -o " + quoted(dir / "no-such-dir" / "a.png"),
                                    quoted(height) + " -o " + quoted(dir / "a.unknownformat")}) {
        auto result = normalmap(args);
        EXPECT_EQ(result.exitCode, 1) << args;
        EXPECT_EQ(lineCount(result.err), 1u) << args << ": " << result.err;
        EXPECT_EQ(result.err.rfind("reflect-normalmap: ", 0), 0u) << args << ": " << result.err;
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(NormalmapCli, UsageErrorsExitTwoWithOneLine) {
    for (const char* args : {"", "--bogus", "h.png", "-o n.png", "h.png -o", "h.png -o n.png --strength",
                             "h.png -o n.png --strength abc", "h.png -o n.png --strength inf",
                             "h.png -o n.png --wrap --clamp", "a.png b.png -o n.png"}) {
        auto result = normalmap(args);
        EXPECT_EQ(result.exitCode, 2) << args;
        EXPECT_EQ(lineCount(result.err), 1u) << args << ": " << result.err;
        EXPECT_EQ(result.err.rfind("reflect-normalmap: ", 0), 0u) << args << ": " << result.err;
    }
}

}  // namespace
