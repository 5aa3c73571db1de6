// Whole scenes from files: the project's default scene against its reference
// image, and a real third-party model.

#include <filesystem>

#include <gtest/gtest.h>

#include "engine/camera.h"
#include "engine/scene_loader.h"
#include "image_compare.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

TEST(SceneRender, DefaultSceneMatchesItsReferenceImage) {
    engine::Scene scene = engine::loadScene(test::sourceDir() / "scenes" / "default" / "default.gltf");
    ASSERT_FALSE(scene.cameraInstances.empty()) << "the default scene should bring its own camera";
    test::RenderRequest request;
    request.width = 320;
    request.height = 180;
    request.samples = 4;  // as the CLI renders it
    engine::View view = engine::viewFromSceneCamera(scene, scene.cameraInstances[0], 320.0f / 180.0f);
    engine::Pixels pixels = test::render(scene, view, request);
    // Rasterisers differ in the last bit and at edges: small differences on
    // a few pixels are allowed, not a shift in shading.
    test::ImageTolerance tolerance;
    tolerance.maxChannelDifference = 12;
    tolerance.maxDifferingFraction = 0.005;
    tolerance.maxMeanDifference = 1.0;
    EXPECT_TRUE(test::matchesGolden(pixels, "default_scene", test::outputDir("default_scene"), tolerance));
}

TEST(SceneRender, DamagedHelmetRendersWithItsTextures) {
    const fs::path helmet = test::sharedAssetsDir() / "models" / "DamagedHelmet" / "DamagedHelmet.gltf";
    if (!fs::exists(helmet)) GTEST_SKIP() << "shared assets not found at " << helmet << ": skipping the helmet";
    engine::Scene scene = engine::loadScene(helmet);
    test::RenderRequest request;
    request.width = request.height = 256;
    request.samples = 4;
    engine::View view = engine::viewLookAt({0, 0, 3.2f}, {0, 0, 0}, {0, 1, 0}, glm::radians(45.0f), 1.0f);
    engine::Pixels pixels = test::render(scene, view, request);
    engine::writeImage(test::outputDir("helmet") / "helmet.png", pixels);

    // The helmet covers the middle of the frame; the sky background is a
    // smooth vertical gradient, so a covered pixel differs from the row's
    // corner pixel, and the visor's emissive ring is a saturated cyan.
    size_t covered = 0, emissive = 0;
    for (uint32_t y = 0; y < 256; ++y)
        for (uint32_t x = 0; x < 256; ++x) {
            glm::vec3 c = test::pixelBytes(pixels, x, y), background = test::pixelBytes(pixels, 0, y);
            if (glm::length(c - background) > 20.0f) ++covered;
            if (c.g > 150 && c.b > 150 && c.r < 110) ++emissive;
        }
    EXPECT_GT(covered, 256u * 256u / 5) << "the helmet should fill a good part of the frame";
    EXPECT_GT(emissive, 30u) << "the emissive texture should show";
}

}  // namespace
