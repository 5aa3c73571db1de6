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

}  // namespace
