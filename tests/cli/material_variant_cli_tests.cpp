// KHR_materials_variants on the command line: --list-variants, --variant by
// name or index, and a variant the file lacks.

#include <gtest/gtest.h>

#include "gltf_files.h"
#include "reflect/image/image_io.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using test::quoted;

// A quad filling the view, unlit red; the variant "blue" makes it blue.
fs::path writeVariantScene(const fs::path& dir) {
    gltf::GltfBuilder g;
    const int positions = g.addAccessor(std::vector<float>{-5, -5, 0, 5, -5, 0, 5, 5, 0, -5, 5, 0}, "VEC3", gltf::kFloat,
                                        false, R"("min":[-5,-5,0],"max":[5,5,0])");
    const int indices = g.addAccessor(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, "SCALAR", gltf::kUnsignedShort);
    g.materials = {R"({"name":"red","extensions":{"KHR_materials_unlit":{}},"pbrMetallicRoughness":{"baseColorFactor":[1,0,0,1]}})",
                   R"({"name":"blue","extensions":{"KHR_materials_unlit":{}},"pbrMetallicRoughness":{"baseColorFactor":[0,0,1,1]}})"};
    g.addMesh(R"("POSITION":)" + std::to_string(positions),
              R"("indices":)" + std::to_string(indices) +
                  R"(,"material":0,"extensions":{"KHR_materials_variants":{"mappings":[{"material":1,"variants":[1]}]}})");
    g.nodes = {R"({"mesh":0})", R"({"camera":0,"translation":[0,0,3]})"};
    g.cameras = {R"({"type":"perspective","perspective":{"yfov":0.8,"znear":0.1}})"};
    g.scenes = {R"({"nodes":[0,1]})"};
    g.extraMembers =
        R"("scene":0,"extensionsUsed":["KHR_materials_variants","KHR_materials_unlit"],"extensions":{"KHR_materials_variants":{"variants":[{"name":"plain"},{"name":"blue"}]}})";
    return test::writeGltf(dir, "variants", g.json());
}

TEST(RenderCliVariants, ListsThemAndRendersTheOneNamed) {
    const fs::path dir = test::outputDir("render_variants");
    const fs::path scene = writeVariantScene(dir);
    const test::ToolResult listed = test::runTool(REFLECT_RENDER_TOOL, quoted(scene) + " --list-variants");
    ASSERT_EQ(listed.exitCode, 0) << listed.err;
    EXPECT_EQ(listed.out, "0: plain\n1: blue\n");

    struct Case {
        const char* option;
        glm::vec3 colour;
    };
    for (const Case& c : {Case{"", {255, 0, 0}}, Case{"--variant blue", {0, 0, 255}}, Case{"--variant 1", {0, 0, 255}},
                          Case{"--variant plain", {255, 0, 0}}}) {
        const fs::path out = dir / "out.png";
        const test::ToolResult r = test::runTool(
            REFLECT_RENDER_TOOL, quoted(scene) + " -o " + quoted(out) + " --width 32 --height 32 --tonemap none --validate " + c.option);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_EQ(test::pixelBytes(engine::readImage(out), 16, 16), c.colour) << c.option;
    }
}

TEST(RenderCliVariants, AVariantTheFileLacksIsOneLineAndExitOne) {
    const fs::path dir = test::outputDir("render_variant_missing");
    const fs::path scene = writeVariantScene(dir);
    const test::ToolResult r =
        test::runTool(REFLECT_RENDER_TOOL, quoted(scene) + " -o " + quoted(dir / "out.png") + " --variant green");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("has no material variant 'green' (it has 0 'plain', 1 'blue')"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

}  // namespace
