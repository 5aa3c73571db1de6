// Levels of detail in a frame (RenderSettings::levelOfDetailPixels): the
// main pass draws the level its limit allows, and a simplified sphere keeps
// its silhouette within that limit.

#include <cmath>

#include <gtest/gtest.h>

#include "reflect/scene/camera.h"
#include "reflect/scene/levels_of_detail.h"
#include "scene_builder.h"
#include "test_support.h"
#include "uv_sphere.h"
#include "validation.h"

namespace {

constexpr uint32_t kSize = 64;
constexpr float kDistance = 8.0f;
constexpr float kFov = 0.349066f;  // 20 degrees

// The unit sphere, emitting white, seen from kDistance on +Z.
engine::Scene sphereScene() {
    test::SceneBuilder b;
    const test::TriangleList sphere = test::uvSphere(64, 32);
    b.addMesh(sphere.vertices, sphere.indices, b.addMaterial(test::emissiveMaterial(glm::vec3(1.0f))));
    b.addNoLight();
    return b.build();
}

engine::View frontView() {
    return engine::viewLookAt({0, 0, kDistance}, {0, 0, 0}, {0, 1, 0}, kFov, 1.0f, 0.1f, 100.0f);
}

test::RenderRequest request(float detailPixels) {
    test::RenderRequest r;
    r.width = r.height = kSize;
    r.settings.tonemap = engine::Tonemap::None;
    r.settings.sky.intensity = 0.0f;
    r.settings.levelOfDetailPixels = detailPixels;
    return r;
}

// The sphere's silhouette: a circle about the frame's centre of this many pixels.
float silhouetteRadius() {
    const float angle = std::asin(1.0f / kDistance);
    return std::tan(angle) / std::tan(0.5f * kFov) * 0.5f * float(kSize);
}

float distanceFromCentre(uint32_t x, uint32_t y) {
    return std::hypot(x + 0.5f - 0.5f * kSize, y + 0.5f - 0.5f * kSize);
}

TEST(LevelsOfDetail, ASimplifiedSphereKeepsItsSilhouetteWithinTheLimit) {
    // A level is drawn where it strays at most a pixel: the silhouette,
    // whose vertices stay on the sphere, moves in by at most that.
    engine::Scene scene = sphereScene();
    engine::addLevelsOfDetail(scene);
    ASSERT_FALSE(scene.meshes[0].primitives[0].levelsOfDetail.empty());
    const float radius = silhouetteRadius();
    for (float limit : {0.0f, 1.0f, 2.0f}) {
        const engine::Pixels p = test::render(scene, frontView(), request(limit));
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const float r = distanceFromCentre(x, y);
                const float value = test::pixelLinear(p, x, y).g;
                if (r < radius - limit - 0.25f) {
                    ASSERT_NEAR(value, 1.0f, 0.01f) << limit << " px, " << x << "," << y;
                }
                if (r > radius + 0.25f) {
                    ASSERT_EQ(value, 0.0f) << limit << " px, " << x << "," << y;
                }
            }
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(LevelsOfDetail, TheMainPassDrawsTheCoarsestLevelItsLimitAllows) {
    // A level made by hand, unmistakable: the upper half of the sphere's
    // triangles, said to stray 0.01 units. Seen from the bounds' nearest
    // point (kDistance - sqrt(3)), at their angular radius (asin(sqrt(3) /
    // kDistance): 1 / cos^2 = 1 / (1 - 3 / 64)), that is 0.30 pixels.
    engine::Scene scene = sphereScene();
    engine::Primitive& sphere = scene.meshes[0].primitives[0];
    engine::LevelOfDetail upper{uint32_t(scene.indices.size()), 0, 0.01f};
    for (uint32_t i = sphere.firstIndex; i < sphere.firstIndex + sphere.indexCount; i += 3) {
        float y = 0.0f;
        for (uint32_t k = 0; k < 3; ++k) y += scene.vertices[scene.indices[i + k]].position.y;
        if (y <= 0.0f) continue;
        scene.indices.insert(scene.indices.end(), scene.indices.begin() + i, scene.indices.begin() + i + 3);
        upper.indexCount += 3;
    }
    sphere.levelsOfDetail = {upper};
    const float pixelsPerUnit = 0.5f * kSize / std::tan(0.5f * kFov) / (kDistance - std::sqrt(3.0f));
    ASSERT_NEAR(0.01f * pixelsPerUnit / (1.0f - 3.0f / (kDistance * kDistance)), 0.303f, 0.001f);

    const float radius = silhouetteRadius();
    for (float limit : {0.0f, 0.3f, 0.31f, 5.0f}) {
        const bool upperOnly = limit >= 0.31f;
        const engine::Pixels p = test::render(scene, frontView(), request(limit));
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                if (distanceFromCentre(x, y) > radius - 1.0f) continue;
                const bool lowerHalf = y + 0.5f > 0.5f * kSize + 1.5f;  // rows run down
                const bool upperHalf = y + 0.5f < 0.5f * kSize - 1.5f;
                const float value = test::pixelLinear(p, x, y).g;
                if (upperHalf || (lowerHalf && !upperOnly)) {
                    ASSERT_NEAR(value, 1.0f, 0.01f) << limit << " px, " << x << "," << y;
                }
                if (lowerHalf && upperOnly) {
                    ASSERT_EQ(value, 0.0f) << limit << " px, " << x << "," << y;
                }
            }
    }
    EXPECT_VALIDATION_SILENT();
}

}  // namespace
