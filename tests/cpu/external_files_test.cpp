// External files are found relative to the glTF file's folder, never the
// working directory; confined (LoadOptions::confineFilesToFolder), a hostile
// URI cannot make the loader read outside that folder. A buffer's data may
// be longer than its byteLength.

#include <fstream>

#include "loader_test_support.h"

using namespace loader_test;

namespace {

TEST(ExternalFiles, UrisLeadingOutOfTheFolderAreReadUnlessFilesAreConfined) {
    TempDir dir;
    std::filesystem::create_directory(dir.path() / "scene");
    GltfBuilder g;
    g.addMesh(R"("POSITION": )" + std::to_string(g.addPositions(kTriangle)));
    // The same bytes exist outside the scene's folder and inside it.
    dir.write("outside.bin", g.bin.bytes());
    dir.write("scene/inside.bin", g.bin.bytes());
    const std::filesystem::path escaping = dir.path() / "scene" / "escaping.gltf";
    std::ofstream(escaping) << g.json("../outside.bin");
    // glTF allows it: a sibling folder of textures is common.
    EXPECT_EQ(engine::loadScene(escaping).vertices.size(), 3u);

    engine::LoadOptions confined;
    confined.confineFilesToFolder = true;
    const std::string message = loadError(escaping, confined);
    EXPECT_NE(message.find("'../outside.bin' is outside the glTF file's folder, and files are confined to it"),
              std::string::npos)
        << message;

    // An absolute path is joined to the folder, as tinygltf does, and not found.
    const std::filesystem::path absolute = dir.path() / "scene" / "absolute.gltf";
    std::ofstream(absolute) << g.json((dir.path() / "outside.bin").string());
    EXPECT_NE(loadError(absolute).find("outside.bin"), std::string::npos);
    EXPECT_NE(loadError(absolute, confined).find("outside.bin"), std::string::npos);

    const std::filesystem::path inside = dir.path() / "scene" / "inside.gltf";
    std::ofstream(inside) << g.json("inside.bin");
    EXPECT_EQ(engine::loadScene(inside, confined).vertices.size(), 3u);
}

TEST(ExternalFiles, NotTheWorkingDirectory) {
    TempDir dir;
    std::filesystem::create_directory(dir.path() / "scene");
    GltfBuilder g;
    g.addMesh(R"("POSITION": )" + std::to_string(g.addPositions(kTriangle)));
    dir.write("only_here.bin", g.bin.bytes());
    const std::filesystem::path path = dir.path() / "scene" / "elsewhere.gltf";
    std::ofstream(path) << g.json("only_here.bin");
    const std::filesystem::path before = std::filesystem::current_path();
    std::filesystem::current_path(dir.path());
    const std::string message = loadError(path);
    std::filesystem::current_path(before);
    EXPECT_NE(message.find("only_here.bin"), std::string::npos) << message;
}

// glTF-Validator's BUFFER_BYTE_LENGTH_MISMATCH is for data shorter than
// byteLength only; tinygltf wanted the two equal.
TEST(ExternalFiles, ABuffersDataMayBeLongerThanItsByteLength) {
    TempDir dir;
    GltfBuilder g;
    g.addMesh(R"("POSITION": )" + std::to_string(g.addPositions(kTriangle)));
    std::vector<uint8_t> longer = g.bin.bytes();
    longer.insert(longer.end(), 100, 0xAB);
    dir.write("longer+1.bin", longer);
    const engine::Scene external = engine::loadScene(dir.write("external.gltf", g.json("longer+1.bin")));
    EXPECT_EQ(external.vertices.size(), 3u);
    EXPECT_TRUE(external.warnings.empty()) << external.warnings.front();

    const engine::Scene embedded = engine::loadScene(dir.write("embedded.gltf", g.json(gltf::dataUri(longer))));
    EXPECT_EQ(embedded.vertices.size(), 3u);

    // Shorter is still an error.
    std::vector<uint8_t> shorter = g.bin.bytes();
    shorter.resize(shorter.size() - 4);
    dir.write("shorter.bin", shorter);
    EXPECT_NE(loadError(dir.write("short.gltf", g.json("shorter.bin"))).find("shorter.bin"), std::string::npos);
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
