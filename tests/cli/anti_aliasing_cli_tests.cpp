// --aa as a user meets it: the modes it takes, what it refuses, --samples as
// its synonym, what the timing line says, and the sizes it writes.

#include <string>

#include <gtest/gtest.h>

#include "reflect/image/image_io.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

test::ToolResult render(const std::string& arguments) { return test::runTool(REFLECT_RENDER_TOOL, arguments); }

TEST(AntiAliasingCli, BadModesAreRefusedWithOneLineNamingTheChoices) {
    const fs::path out = test::outputDir("cli_aa_bad") / "x.png";
    for (const char* args : {"--aa", "--aa fxaa4", "--aa MSAA4", "--aa ''", "--samples 3", "--samples 16",
                             "--samples two", "--aa fxaa --samples 4", "--samples 4 --aa msaa4"}) {
        const test::ToolResult result = render(std::string(args) + " -o '" + out.string() + "'");
        EXPECT_EQ(result.exitCode, 2) << args;
        EXPECT_EQ(result.err.rfind("reflect-render: ", 0), 0u) << args << ": " << result.err;
        EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << args << ": " << result.err;
        EXPECT_FALSE(fs::exists(out)) << args;
    }
    const test::ToolResult unknown = render("--aa smaa");
    EXPECT_NE(unknown.err.find("--aa expects one of fxaa, msaa2, msaa4, msaa8, none, ssaa2, ssaa4, not 'smaa'"),
              std::string::npos)
        << unknown.err;
    const test::ToolResult both = render("--aa fxaa --samples 4");
    EXPECT_NE(both.err.find("exclude each other"), std::string::npos) << both.err;
}

TEST(AntiAliasingCli, HelpDescribesEveryModeTheSynonymAndTheDefault) {
    const test::ToolResult help = render("--help");
    ASSERT_EQ(help.exitCode, 0);
    for (const char* text : {"--aa MODE", "fxaa", "msaa8", "ssaa2", "ssaa4", "--samples N", "--aa msaaN", "Default"})
        EXPECT_NE(help.out.find(text), std::string::npos) << text;
}

TEST(AntiAliasingCli, SamplesIsMultisamplingByAnotherName) {
    const fs::path dir = test::outputDir("cli_aa_samples");
    const std::string size = " --width 96 --height 64";
    for (const auto& [samples, aa] : {std::pair{"1", "none"}, std::pair{"2", "msaa2"}}) {
        const fs::path a = dir / (std::string("samples") + samples + ".png"), b = dir / (std::string(aa) + ".png");
        const test::ToolResult bySamples = render(std::string("--samples ") + samples + size + " -o '" + a.string() + "'");
        const test::ToolResult byAa = render(std::string("--aa ") + aa + size + " -o '" + b.string() + "'");
        ASSERT_EQ(bySamples.exitCode, 0) << bySamples.err;
        ASSERT_EQ(byAa.exitCode, 0) << byAa.err;
        EXPECT_EQ(engine::readImage(a).rgba, engine::readImage(b).rgba) << samples << " vs " << aa;
    }
}

TEST(AntiAliasingCli, EachModeWritesTheRequestedSizeAndTimesItsPostPass) {
    const fs::path dir = test::outputDir("cli_aa_modes");
    struct Mode {
        const char* name;
        const char* gpu;  // what the GPU line says of the passes
    };
    for (const Mode& mode : {Mode{"none", "(100x60, 1 sample(s)), no post pass"},
                             Mode{"fxaa", "(100x60, 1 sample(s)), post pass: fxaa "},
                             Mode{"msaa4", "(100x60, 4 sample(s)), no post pass"},
                             Mode{"ssaa2", "(200x120, 1 sample(s)), post pass: downsample "},
                             Mode{"ssaa4", "(400x240, 1 sample(s)), post pass: downsample "}}) {
        const fs::path out = dir / (std::string(mode.name) + ".png");
        const test::ToolResult result =
            render(std::string("--aa ") + mode.name + " --width 100 --height 60 --validate -o '" + out.string() + "'");
        ASSERT_EQ(result.exitCode, 0) << mode.name << ": " << result.err;
        EXPECT_NE(result.out.find(mode.gpu), std::string::npos) << mode.name << ": " << result.out;
        const engine::Pixels pixels = engine::readImage(out);
        EXPECT_EQ(pixels.width, 100u) << mode.name;
        EXPECT_EQ(pixels.height, 60u) << mode.name;
    }
}

TEST(AntiAliasingCli, SupersamplingBeyondTheDevicesLimitIsOneClearError) {
    const fs::path out = test::outputDir("cli_aa_too_big") / "x.png";
    const test::ToolResult result = render("--aa ssaa4 --width 16384 --height 16 -o '" + out.string() + "'");
    EXPECT_EQ(result.exitCode, 1) << result.out;
    EXPECT_NE(result.err.find("supersampled size 65536x64"), std::string::npos) << result.err;
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << result.err;
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
