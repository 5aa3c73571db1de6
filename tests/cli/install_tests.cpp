// The installed tree as a user meets it: `cmake --install` into a prefix of
// its own, the programs there finding their data, and a project of the
// user's (examples/render_png) that finds the engine with find_package and
// renders through its API.

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "image_compare.h"
#include "reflect/image/image_io.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

std::string quote(const fs::path& path) { return "'" + path.string() + "'"; }

test::ToolResult cmake(const std::string& arguments) { return test::runTool(REFLECT_CMAKE_COMMAND, arguments); }

bool fileContains(const fs::path& file, const std::string& text) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    return bytes.find(text) != std::string::npos;
}

TEST(InstalledTree, ProgramsFindTheirDataAndAConsumerProjectRendersThroughTheLibrary) {
    if (test::kSanitizedBuild)
        GTEST_SKIP() << "a sanitized build is not for installing: its libraries need the sanitizers' runtime in "
                        "every consumer";
    // What is found must be found from the install alone.
    unsetenv("REFLECT_DATA_DIR");
    const fs::path dir = test::outputDir("installed_tree");
    const fs::path prefix = dir / "prefix";
    auto install = cmake("--install " + quote(REFLECT_BINARY_DIR) + " --prefix " + quote(prefix));
    ASSERT_EQ(install.exitCode, 0) << install.out << install.err;

    // Names that cannot collide on a PATH, the default scene beside them, the
    // headers and the CMake package.
    std::vector<std::string> programs = {"reflect-render", "reflect-compare", "reflect-normalmap", "reflect-benchmark"};
    if (REFLECT_VIEWER_BUILT) programs.push_back("reflect-viewer");
    for (const std::string& program : programs) {
        const fs::path file = prefix / "bin" / program;
        ASSERT_TRUE(fs::is_regular_file(file)) << file;
        EXPECT_FALSE(fileContains(file, test::sourceDir().string())) << file << " names the source tree";
    }
    const fs::path scene = prefix / "share/reflect/scenes/default/default.gltf";
    EXPECT_TRUE(fs::is_regular_file(scene)) << scene;
    EXPECT_TRUE(fs::is_regular_file(prefix / "include/reflect/passes/renderer.h"));
    EXPECT_TRUE(fs::is_regular_file(prefix / REFLECT_INSTALL_LIBDIR / "cmake/reflect/reflectConfig.cmake"));

    // The installed render tool finds the installed default scene by itself.
    const fs::path toolImage = dir / "tool.png";
    auto render = test::runTool((prefix / "bin/reflect-render").string(),
                                "-o " + quote(toolImage) + " --width 640 --height 360");
    ASSERT_EQ(render.exitCode, 0) << render.err;
    // ... and the installed image module, which writes the formats without a
    // codec of the engine's own.
    const fs::path tiff = dir / "tool.tif";
    auto throughModule = test::runTool((prefix / "bin/reflect-render").string(),
                                       "-o " + quote(tiff) + " --width 64 --height 36");
    ASSERT_EQ(throughModule.exitCode, 0) << throughModule.err;
    EXPECT_EQ(engine::readImage(tiff).width, 64u);

    const fs::path consumer = dir / "consumer";
    auto configure = cmake("-S " + quote(test::sourceDir() / "examples/render_png") + " -B " + quote(consumer) + " -G " +
                           quote(REFLECT_CMAKE_GENERATOR) + " -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=" +
                           quote(REFLECT_CXX_COMPILER) + " -DCMAKE_PREFIX_PATH=" + quote(prefix));
    ASSERT_EQ(configure.exitCode, 0) << configure.out << configure.err;
    // The package in the prefix, not one installed on the machine.
    EXPECT_TRUE(fileContains(consumer / "CMakeCache.txt",
                             "reflect_DIR:PATH=" + (prefix / REFLECT_INSTALL_LIBDIR / "cmake/reflect").string()));
    auto build = cmake("--build " + quote(consumer));
    ASSERT_EQ(build.exitCode, 0) << build.out << build.err;

    const fs::path image = dir / "consumer.png";
    auto run = test::runTool((consumer / "render_png").string(), quote(scene) + " " + quote(image));
    ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
    // The example's defaults are the tool's: the same scene camera, settings
    // and probes give the same picture.
    const test::ImageComparison same =
        test::compareImages(engine::readImage(image), engine::readImage(toolImage), 2, nullptr);
    EXPECT_TRUE(same.passes({2, 0.0, 0.01})) << "differing fraction " << same.differingFraction << ", mean difference "
                                             << same.meanDifference;
}

}  // namespace
