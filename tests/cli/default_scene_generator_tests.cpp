// The committed default scene is exactly what its generator writes.

#include <iterator>

#include <gtest/gtest.h>

#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::readFile;

TEST(DefaultSceneGenerator, ReproducesTheCommittedSceneByteForByte) {
    const fs::path dir = test::outputDir("generated_default_scene");
    auto result = test::runTool(REFLECT_MAKE_SCENE_TOOL, "'" + dir.string() + "'");
    ASSERT_EQ(result.exitCode, 0) << result.err;

    const fs::path committed = test::sourceDir() / "scenes" / "default";
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(committed)) {
        const fs::path generated = dir / entry.path().filename();
        ASSERT_TRUE(fs::exists(generated)) << "the generator no longer writes " << entry.path().filename();
        EXPECT_TRUE(readFile(entry.path()) == readFile(generated))
            << entry.path().filename() << " differs from the generator's output: regenerate scenes/default";
        ++files;
    }
    EXPECT_EQ(size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())), files)
        << "the generator writes files that are not committed";
}

}  // namespace
