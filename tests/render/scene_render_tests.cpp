// Whole scenes from files: the project's default scene against its reference
// image, and a real third-party model.

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "image_compare.h"
#include "reflect/load/scene_loader.h"
#include "reflect/scene/animate.h"
#include "reflect/scene/camera.h"
#include "test_support.h"
#include "validation.h"

namespace {

namespace fs = std::filesystem;

TEST(SceneRender, DefaultSceneMatchesItsReferenceImage) {
    engine::Scene scene = engine::loadScene(test::sourceDir() / "scenes" / "default" / "default.gltf");
    ASSERT_FALSE(scene.cameraInstances.empty()) << "the default scene should bring its own camera";
    test::RenderRequest request;
    request.width = 320;
    request.height = 180;
    request.samples = 4;                      // as the CLI renders it,
    request.probes = engine::ProbeOptions{};  // with live reflections
    engine::View view = engine::viewFromSceneCamera(scene, scene.cameraInstances[0], 320.0f / 180.0f);
    engine::Pixels pixels = test::render(scene, view, request);
    // Rasterisers differ in the last bit and at edges: small differences on
    // a few pixels are allowed, not a shift in shading.
    test::ImageTolerance tolerance;
    tolerance.maxChannelDifference = 12;
    tolerance.maxDifferingFraction = 0.005;
    tolerance.maxMeanDifference = 1.0;
    EXPECT_TRUE(test::matchesGolden(pixels, "default_scene", test::outputDir("default_scene"), tolerance));
    EXPECT_VALIDATION_SILENT();
}

TEST(SceneRender, AFrameOfASequenceEqualsTheSameFrameRenderedAlone) {
    // The default scene animated frame by frame, its probe faces captured
    // only when what they see changes: frame T is the frame a single render
    // at time T makes, every face captured afresh.
    engine::Scene scene = engine::loadScene(test::sourceDir() / "scenes" / "default" / "default.gltf");
    ASSERT_FALSE(scene.animations.empty());
    const engine::View view = engine::viewFromSceneCamera(scene, scene.cameraInstances[0], 160.0f / 90.0f);
    test::RenderRequest request;
    request.width = 160;
    request.height = 90;
    request.probes = engine::ProbeOptions{};
    request.probes->size = 32;
    test::RenderRequest sequenceRequest = request;
    sequenceRequest.settings.probeUpdate = engine::ProbeUpdate::OnChange;
    test::FrameRenderer sequence(scene, sequenceRequest);
    engine::Pixels last;
    const float seconds = 0.4f;
    for (int frame = 0; frame <= 12; ++frame) {
        engine::animateScene(sequence.scene().scene(), seconds * float(frame) / 12.0f);
        last = sequence.frame(view);
    }
    // Faces went unchanged between frames, and others did not.
    const uint64_t captured = sequence.scene().probeSchedule().capturedFaces();
    const uint64_t allFaces = 13u * 6u * sequence.scene().probeCount();
    EXPECT_LT(captured, allFaces);
    EXPECT_GT(captured, 6u * sequence.scene().probeCount());

    engine::animateScene(scene, seconds);
    EXPECT_EQ(last.rgba, test::render(scene, view, request).rgba);
    EXPECT_VALIDATION_SILENT();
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
    EXPECT_VALIDATION_SILENT();
}

TEST(SceneRender, DamagedHelmetNormalMapShowsWhereTheMapHasDetail) {
    // The helmet has no TANGENT: the loader generates them. Shading with and
    // without its normal map must differ clearly, and most where the map's
    // texels lean away from flat (seams, rivets, panel edges).
    const fs::path helmet = test::sharedAssetsDir() / "models" / "DamagedHelmet" / "DamagedHelmet.gltf";
    if (!fs::exists(helmet)) GTEST_SKIP() << "shared assets not found at " << helmet << ": skipping the helmet";
    const engine::Scene scene = engine::loadScene(helmet);
    const engine::View view =
        engine::viewLookAt({1.2f, 0.4f, 1.6f}, {0.2f, 0.1f, 0.3f}, {0, 1, 0}, glm::radians(30.0f), 1.0f);
    test::RenderRequest request;
    request.width = request.height = 256;
    const engine::Pixels mapped = test::render(scene, view, request);
    request.settings.normalMaps = false;
    const engine::Pixels flat = test::render(scene, view, request);
    request.settings.normalMaps = true;
    request.settings.debugView = engine::DebugView::NormalTexel;
    const engine::Pixels texels = test::render(scene, view, request);
    const engine::Pixels background = test::render(engine::Scene{}, view, request);
    const fs::path out = test::outputDir("helmet_normal_map");
    engine::writeImage(out / "with_normal_map.png", mapped);
    engine::writeImage(out / "without_normal_map.png", flat);
    engine::writeImage(out / "normal_texels.png", texels);

    double detailSum = 0, flatSum = 0;
    size_t detailCount = 0, flatCount = 0;
    for (uint32_t y = 0; y < 256; ++y)
        for (uint32_t x = 0; x < 256; ++x) {
            glm::vec3 texel = test::pixelBytes(texels, x, y);
            if (texel == test::pixelBytes(background, x, y)) continue;  // not the helmet
            glm::vec3 d = glm::abs(test::pixelBytes(mapped, x, y) - test::pixelBytes(flat, x, y));
            float difference = std::max({d.r, d.g, d.b});
            // The texel's lean away from (0, 0, 1), as stored: 128 is zero.
            float lean = std::max(std::abs(texel.r - 128.0f), std::abs(texel.g - 128.0f));
            if (lean > 20.0f) {
                detailSum += difference;
                ++detailCount;
            } else if (lean < 6.0f) {
                flatSum += difference;
                ++flatCount;
            }
        }
    ASSERT_GT(detailCount, 500u);
    ASSERT_GT(flatCount, 500u);
    const double detail = detailSum / double(detailCount), flatMean = flatSum / double(flatCount);
    RecordProperty("difference_where_detailed", std::to_string(detail));
    RecordProperty("difference_where_flat", std::to_string(flatMean));
    EXPECT_GT(detail, 12.0) << "the normal map barely changes the shading where it has detail";
    EXPECT_GT(detail, 3.0 * flatMean) << "the shading changes as much where the map is flat";
    EXPECT_VALIDATION_SILENT();
}

}  // namespace
