// The error table's scenes: their generator writes the same files every run,
// and each renders with validation silent and its mirrors given probes, and
// ray-traces.


#include <gtest/gtest.h>

#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::readFile;

using test::quoted;

struct TableScene {
    const char* name;
    int probes;  // its mirrors, and the rough spheres that ask for one
};
const TableScene kScenes[] = {{"mirror_room", 1}, {"facing_mirrors", 2}, {"concave_mirror", 1}, {"rough_spheres", 5}};

TEST(ReflectionScenes, TheGeneratorWritesTheSameFilesEveryRun) {
    const fs::path first = test::outputDir("reflection_scenes_first"),
                   second = test::outputDir("reflection_scenes_second");
    for (const fs::path& dir : {first, second}) {
        const test::ToolResult r = test::runTool(REFLECT_MAKE_REFLECTION_SCENES_TOOL, quoted(dir));
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    for (const TableScene& scene : kScenes)
        for (const char* extension : {".gltf", ".bin"}) {
            const std::string name = std::string(scene.name) + extension;
            ASSERT_TRUE(fs::exists(first / name)) << name;
            EXPECT_TRUE(readFile(first / name) == readFile(second / name)) << name;
        }
}

TEST(ReflectionScenes, EachRendersWithItsProbesAndRayTraces) {
    const fs::path dir = test::outputDir("reflection_scenes_render");
    ASSERT_EQ(test::runTool(REFLECT_MAKE_REFLECTION_SCENES_TOOL, quoted(dir)).exitCode, 0);
    for (const TableScene& scene : kScenes) {
        const fs::path gltf = dir / (std::string(scene.name) + ".gltf");
        const std::string size = " --width 96 --height 54";
        const test::ToolResult raster = test::runTool(
            REFLECT_RENDER_TOOL, quoted(gltf) + size + " --probe-size 32 --validate -o " + quoted(dir / "raster.png"));
        EXPECT_EQ(raster.exitCode, 0) << scene.name << ": " << raster.err;
        EXPECT_EQ(raster.err.find("warning"), std::string::npos) << scene.name << ": " << raster.err;
        EXPECT_NE(raster.out.find("GPU: " + std::to_string(scene.probes) + " probe(s)"), std::string::npos)
            << scene.name << ": " << raster.out;
        const test::ToolResult traced = test::runTool(
            REFLECT_RENDER_TOOL, quoted(gltf) + size + " --raytrace --spp 1 -o " + quoted(dir / "traced.png"));
        EXPECT_EQ(traced.exitCode, 0) << scene.name << ": " << traced.err;
    }
}

}  // namespace
