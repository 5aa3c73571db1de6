// External files come only from the glTF file's own folder: a hostile URI
// cannot make the loader read elsewhere.

#include <fstream>

#include "loader_test_support.h"

using namespace loader_test;

namespace {

TEST(ExternalFiles, UrisLeadingOutOfTheFolderAreRefused) {
    TempDir dir;
    std::filesystem::create_directory(dir.path() / "scene");
    GltfBuilder g;
    g.addMesh(R"("POSITION": )" + std::to_string(g.addPositions(kTriangle)));
    // The same bytes exist outside the scene's folder and inside it.
    dir.write("outside.bin", g.bin.bytes());
    dir.write("scene/inside.bin", g.bin.bytes());
    const std::filesystem::path escaping = dir.path() / "scene" / "escaping.gltf";
    std::ofstream(escaping) << g.json("../outside.bin");
    const std::string message = loadError(escaping);
    EXPECT_NE(message.find("outside.bin"), std::string::npos) << message;

    const std::filesystem::path absolute = dir.path() / "scene" / "absolute.gltf";
    std::ofstream(absolute) << g.json((dir.path() / "outside.bin").string());
    EXPECT_NE(loadError(absolute).find("outside.bin"), std::string::npos);

    const std::filesystem::path inside = dir.path() / "scene" / "inside.gltf";
    std::ofstream(inside) << g.json("inside.bin");
    EXPECT_EQ(engine::loadScene(inside).vertices.size(), 3u);
}

// A '+' in a file name is itself, not a space (tinygltf would decode it as
// one); %20 is still a space. A byte order mark before the JSON is skipped.
TEST(ExternalFiles, PlusSignsAndPercentEscapesInUris) {
    TempDir dir;
    GltfBuilder g;
    g.addMesh(R"("POSITION": )" + std::to_string(g.addPositions(kTriangle)), R"("material":0)");
    g.materials = {R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}})"};
    g.textures = {R"({"source":0})"};
    g.images = {R"({"uri":"red+green.png"})"};
    dir.write("mesh+data 1.bin", g.bin.bytes());
    dir.write("red+green.png", encodePng(1, 1, 3, {255, 0, 0}));
    const std::filesystem::path path = dir.write("plus.gltf", "\xEF\xBB\xBF" + g.json("mesh+data%201.bin"));
    const engine::Scene scene = engine::loadScene(path);
    EXPECT_EQ(scene.vertices.size(), 3u);
    ASSERT_EQ(scene.images.size(), 1u);
    EXPECT_EQ(scene.images[0].rgba8, (std::vector<uint8_t>{255, 0, 0, 255}));
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
}

}  // namespace
