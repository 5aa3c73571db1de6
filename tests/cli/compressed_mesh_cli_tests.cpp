// Draco and meshopt files through reflect-render: a losslessly compressed
// grid renders exactly as its plain original, and without the Draco module a
// Draco file is one line naming it.

#include <algorithm>

#include <gtest/gtest.h>

#include "compressed_documents.h"
#include "gltf_files.h"
#include "reflect/image/image_io.h"
#include "run_tool.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kSize = " --width 96 --height 96 --samples 1";

using test::quoted;

test::ToolResult render(const std::string& program, const fs::path& scene, const fs::path& image) {
    return test::runTool(program, quoted(scene) + " -o " + quoted(image) + kSize);
}

TEST(CompressedMeshCli, LosslessDracoAndMeshoptRenderAsThePlainGrid) {
    const fs::path dir = test::outputDir("cli_compressed_meshes");
    const fs::path plain = test::writeGltf(dir, "plain", test::plainGridDocument().json());
    const fs::path draco = test::writeGltf(dir, "draco", test::dracoDocument(test::encodeDracoGrid(false, dir)).json());
    const fs::path meshopt = test::writeGltf(dir, "meshopt", test::meshoptDocument(false).json());
    for (const fs::path& scene : {plain, draco, meshopt}) {
        const test::ToolResult result = render(REFLECT_RENDER_TOOL, scene, fs::path(scene).replace_extension(".png"));
        ASSERT_EQ(result.exitCode, 0) << scene << ": " << result.err;
    }
    const engine::Pixels expected = engine::readImage(dir / "plain.png");
    // The grid covers much of the frame (not an empty render that would match anything).
    const size_t background = size_t(
        std::count_if(expected.rgba.begin(), expected.rgba.end(), [&](uint8_t v) { return v == expected.rgba[0]; }));
    EXPECT_LT(background, expected.rgba.size() * 3 / 4);
    EXPECT_EQ(engine::readImage(dir / "draco.png").rgba, expected.rgba);
    EXPECT_EQ(engine::readImage(dir / "meshopt.png").rgba, expected.rgba);
}

TEST(CompressedMeshCli, AMissingDracoModuleIsOneLineNamingIt) {
    // A copy of the program in a folder of its own finds no module beside it.
    const fs::path dir = test::outputDir("cli_no_draco_module");
    fs::create_directories(dir / "bin");
    const fs::path copy = dir / "bin" / "reflect-render";
    fs::copy_file(REFLECT_RENDER_TOOL, copy, fs::copy_options::overwrite_existing);
    const fs::path plain = test::writeGltf(dir, "plain", test::plainGridDocument().json());
    const fs::path draco = test::writeGltf(dir, "draco", test::dracoDocument(test::encodeDracoGrid(true, dir)).json());
    setenv("REFLECT_DATA_DIR", test::sourceDir().c_str(), 1);
    const test::ToolResult plainResult = render(copy.string(), plain, dir / "plain.png");
    const test::ToolResult dracoResult = render(copy.string(), draco, dir / "draco.png");
    unsetenv("REFLECT_DATA_DIR");
    for (const char* installed : {REFLECT_MODULE_INSTALL_DIR, REFLECT_MODULE_PACKAGE_DIR})
        if (fs::exists(fs::path(installed) / "libreflect_draco.so"))
            GTEST_SKIP() << "the Draco module is installed in " << installed;
    EXPECT_EQ(plainResult.exitCode, 0) << plainResult.err;
    EXPECT_EQ(dracoResult.exitCode, 1);
    EXPECT_EQ(std::count(dracoResult.err.begin(), dracoResult.err.end(), '\n'), 1) << dracoResult.err;
    EXPECT_NE(dracoResult.err.find("libreflect_draco.so"), std::string::npos) << dracoResult.err;
    EXPECT_FALSE(fs::exists(dir / "draco.png"));
}

}  // namespace
