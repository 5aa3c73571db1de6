// The walker scene: its generator reproduces the committed files, and render
// poses its skinned character at --time, by --animation, validation silent.


#include <gtest/gtest.h>

#include "image_compare.h"
#include "reflect/image/image_io.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::readFile;

using test::quoted;

const fs::path kWalker = test::sourceDir() / "scenes" / "walker" / "walker.gltf";

TEST(WalkerScene, ItsGeneratorReproducesTheCommittedFiles) {
    const fs::path dir = test::outputDir("generated_walker_scene");
    const test::ToolResult result = test::runTool(REFLECT_MAKE_WALKER_TOOL, quoted(dir));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (const char* name : {"walker.gltf", "walker.bin"})
        EXPECT_TRUE(readFile(dir / name) == readFile(kWalker.parent_path() / name))
            << name << " differs from the generator's output: regenerate scenes/walker";
}

// Renders the walker at `time` with `animation` into dir/name.png.
engine::Pixels renderWalker(const fs::path& dir, const std::string& name, const std::string& options) {
    const fs::path out = dir / (name + ".png");
    const test::ToolResult r = test::runTool(
        REFLECT_RENDER_TOOL, quoted(kWalker) + " -o " + quoted(out) + " --width 160 --height 120 --validate " + options);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
    return engine::readImage(out);
}

double differingFraction(const engine::Pixels& a, const engine::Pixels& b) {
    const test::ImageComparison c = test::compareImages(a, b, 2, nullptr);
    EXPECT_TRUE(c.sizeMatches);
    return c.differingFraction;
}

TEST(WalkerScene, WalksAtRenderTimeAndEachAnimationLoopsOnItsOwn) {
    const fs::path dir = test::outputDir("walker_render");
    const engine::Pixels start = renderWalker(dir, "start", "--time 0.25");
    const engine::Pixels later = renderWalker(dir, "later", "--time 2.25");
    EXPECT_GT(differingFraction(start, later), 0.002) << "see " << dir;  // walked a quarter round
    // The walk cycle alone lasts a second: 0.25 s and 1.25 s are one pose.
    const engine::Pixels cycle = renderWalker(dir, "cycle", "--time 0.25 --animation 'walk cycle'");
    const engine::Pixels cycleLater = renderWalker(dir, "cycle_later", "--time 1.25 --animation 0");
    EXPECT_EQ(differingFraction(cycle, cycleLater), 0.0) << "see " << dir;
    EXPECT_GT(differingFraction(cycle, start), 0.002) << "see " << dir;  // without the circle it stays put
}

TEST(WalkerScene, WalksTheSameWhereTheVertexShaderPosesIt) {
    const fs::path dir = test::outputDir("walker_vertex_deformation");
    const engine::Pixels pass = renderWalker(dir, "pass", "--time 2.25");
    const engine::Pixels vertex = renderWalker(dir, "vertex", "--time 2.25 --deformation vertex");
    const engine::Pixels rest = renderWalker(dir, "rest", "");
    EXPECT_LT(differingFraction(pass, vertex), 0.001) << "see " << dir;
    EXPECT_GT(differingFraction(vertex, rest), 0.002) << "see " << dir;
}

TEST(WalkerScene, AnAnimationOrSceneTheFileLacksIsOneLineAndExitOne) {
    const fs::path dir = test::outputDir("walker_bad_choice");
    struct Case {
        const char* options;
        const char* message;
    };
    for (const Case& c : {Case{"--animation run", "has no animation 'run' (it has 0 'walk cycle', 1 'circle')"},
                          Case{"--animation 2", "has no animation '2'"},
                          Case{"--scene 1", "has no scene 1 (the file has 1 scene)"}}) {
        const test::ToolResult r =
            test::runTool(REFLECT_RENDER_TOOL, quoted(kWalker) + " -o " + quoted(dir / "x.png") + " " + c.options);
        EXPECT_EQ(r.exitCode, 1) << c.options;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(dir / "x.png"));
    }
}

}  // namespace
