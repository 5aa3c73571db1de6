// Real-world files from the shared asset folder beside the project; skipped
// where that folder is absent.

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "loader_test_support.h"

namespace {

// REFLECT_SHARED_ASSETS from the environment, else ../shared/assets beside
// the repository (REFLECT_SOURCE_DIR comes from tests/CMakeLists.txt).
std::filesystem::path sharedAssets() {
    if (const char* assets = std::getenv("REFLECT_SHARED_ASSETS"); assets != nullptr && *assets != '\0') return assets;
    return std::filesystem::path(REFLECT_SOURCE_DIR) / ".." / "shared" / "assets";
}

void expectSaneGeometry(const engine::Scene& scene) {
    ASSERT_FALSE(scene.vertices.empty());
    ASSERT_FALSE(scene.indices.empty());
    EXPECT_EQ(scene.indices.size() % 3, 0u);
    for (uint32_t index : scene.indices) ASSERT_LT(index, scene.vertices.size());
    for (const engine::Vertex& v : scene.vertices) {
        ASSERT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y) && std::isfinite(v.position.z));
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
    }
    EXPECT_FALSE(scene.meshInstances.empty());
    EXPECT_FALSE(scene.bounds.empty());
}

}  // namespace

TEST(RealAssets, DamagedHelmet) {
    const std::filesystem::path file = sharedAssets() / "models" / "DamagedHelmet" / "DamagedHelmet.gltf";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "shared asset " << file << " is absent";

    const auto start = std::chrono::steady_clock::now();
    const engine::Scene scene = engine::loadScene(file);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "DamagedHelmet loaded in " << ms << " ms\n";
    RecordProperty("load_ms", std::to_string(ms));

    EXPECT_EQ(scene.indices.size(), 46356u);
    // The file's 14556 vertices, rewelded once MikkTSpace has given each its
    // tangent (the file has none): identical vertices merge, seams split.
    EXPECT_GT(scene.vertices.size(), 14000u);
    EXPECT_LT(scene.vertices.size(), 2u * 14556u);
    for (const engine::Vertex& v : scene.vertices) ASSERT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
    expectSaneGeometry(scene);
    ASSERT_EQ(scene.meshes.size(), 1u);
    ASSERT_EQ(scene.meshes[0].primitives.size(), 1u);
    EXPECT_EQ(scene.meshes[0].primitives[0].material, 0);

    ASSERT_EQ(scene.textures.size(), 5u);
    ASSERT_EQ(scene.images.size(), 5u);
    for (const engine::Image& image : scene.images) {
        EXPECT_EQ(image.width, 2048u) << image.name;
        EXPECT_EQ(image.height, 2048u) << image.name;
        EXPECT_EQ(image.rgba8.size(), size_t{2048} * 2048 * 4) << image.name;
        EXPECT_EQ(image.rgba8[3], 255) << image.name;  // JPEG: opaque
    }
    const engine::Material& material = scene.materials.at(0);
    EXPECT_TRUE(material.baseColorTexture.present());
    EXPECT_TRUE(material.metallicRoughnessTexture.present());
    EXPECT_TRUE(material.normalTexture.present());
    EXPECT_TRUE(material.occlusionTexture.present());
    EXPECT_TRUE(material.emissiveTexture.present());

    // The helmet is about two units across, centred near the origin.
    const glm::vec3 extent = scene.bounds.extent();
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GT(extent[axis], 1.0f);
        EXPECT_LT(extent[axis], 3.0f);
        EXPECT_LT(std::fabs(scene.bounds.center()[axis]), 0.5f);
    }
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(RealAssets, BlenderBasicModels) {
    const std::filesystem::path folder = sharedAssets() / "models" / "blender-basic";
    if (!std::filesystem::is_directory(folder)) GTEST_SKIP() << "shared asset folder " << folder << " is absent";
    int loaded = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".gltf" && ext != ".glb") continue;
        SCOPED_TRACE(entry.path().string());
        const engine::Scene scene = engine::loadScene(entry.path());
        expectSaneGeometry(scene);
        ++loaded;
    }
    EXPECT_GT(loaded, 0);
}
