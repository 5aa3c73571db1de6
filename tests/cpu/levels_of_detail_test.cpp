// Levels of detail (scene/levels_of_detail.h): how much each one leaves out,
// how far its surface strays from the full one, and which primitives get
// none.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "reflect/scene/levels_of_detail.h"
#include "uv_sphere.h"

namespace {

// A unit UV sphere of `segments` x `rings` (64 x 32: 3968 triangles, as the
// default scene's), after `before` other vertices, so that its indices are
// offset as the loader offsets them.
engine::Scene sphereScene(uint32_t segments = 64, uint32_t rings = 32, uint32_t before = 5) {
    const test::TriangleList sphere = test::uvSphere(segments, rings);
    engine::Scene scene;
    scene.vertices.resize(before);
    scene.vertices.insert(scene.vertices.end(), sphere.vertices.begin(), sphere.vertices.end());
    for (uint32_t index : sphere.indices) scene.indices.push_back(index + before);
    engine::Primitive primitive;
    primitive.firstVertex = before;
    primitive.vertexCount = uint32_t(sphere.vertices.size());
    primitive.indexCount = uint32_t(sphere.indices.size());
    primitive.bounds.extend(glm::vec3(-1.0f));
    primitive.bounds.extend(glm::vec3(1.0f));
    scene.meshes.push_back({"sphere", {primitive}});
    return scene;
}

// How far inside the unit sphere the triangles of indices[first, first +
// count) reach, at their centroids and edge midpoints (their vertices lie on it).
float deepestInside(const engine::Scene& scene, uint32_t first, uint32_t count) {
    float deepest = 0.0f;
    for (uint32_t i = first; i + 2 < first + count; i += 3) {
        const glm::vec3 a = scene.vertices[scene.indices[i]].position;
        const glm::vec3 b = scene.vertices[scene.indices[i + 1]].position;
        const glm::vec3 c = scene.vertices[scene.indices[i + 2]].position;
        for (const glm::vec3& p : {(a + b + c) / 3.0f, (a + b) / 2.0f, (b + c) / 2.0f, (c + a) / 2.0f})
            deepest = std::max(deepest, 1.0f - glm::length(p));
    }
    return deepest;
}

TEST(LevelsOfDetail, EachLevelHasAtMostThreeQuartersOfTheLastAndStraysNoFartherThanItsError) {
    engine::Scene scene = sphereScene();
    const size_t fullIndices = scene.indices.size();
    engine::addLevelsOfDetail(scene);
    const engine::Primitive& sphere = scene.meshes[0].primitives[0];
    ASSERT_EQ(sphere.indexCount, 3968u * 3);
    ASSERT_GE(sphere.levelsOfDetail.size(), 3u);
    // The full list's own triangles lie this far inside the sphere: a level
    // strays from the full surface by what it reaches in beyond that.
    const float fullDepth = deepestInside(scene, sphere.firstIndex, sphere.indexCount);
    uint32_t previous = sphere.indexCount;
    float previousError = 0.0f;
    for (const engine::LevelOfDetail& level : sphere.levelsOfDetail) {
        EXPECT_GE(level.firstIndex, fullIndices);  // appended: the full list is untouched
        ASSERT_LE(size_t(level.firstIndex) + level.indexCount, scene.indices.size());
        EXPECT_EQ(level.indexCount % 3, 0u);
        EXPECT_LE(level.indexCount, previous / 4 * 3);
        EXPECT_GE(level.indexCount / 3, 32u);
        for (uint32_t i = 0; i < level.indexCount; ++i) {
            const uint32_t index = scene.indices[level.firstIndex + i];
            ASSERT_GE(index, sphere.firstVertex);
            ASSERT_LT(index, sphere.firstVertex + sphere.vertexCount);
        }
        EXPECT_GT(level.error, previousError);
        EXPECT_LE(level.error, 2.0f * engine::kMostRelativeError * 2.0f);  // twice the estimate, of an extent of 2
        EXPECT_LE(deepestInside(scene, level.firstIndex, level.indexCount) - fullDepth, level.error)
            << level.indexCount / 3 << " triangles";
        previous = level.indexCount;
        previousError = level.error;
    }
}

TEST(LevelsOfDetail, SkinnedMorphingAndSmallPrimitivesGetNoneAndPrimitivesKeepTheirs) {
    engine::Scene scene = sphereScene();
    engine::Scene skinned = scene, morphing = scene, small = sphereScene(8, 6);
    skinned.meshes[0].primitives[0].firstInfluence = 0;
    morphing.meshes[0].primitives[0].morphTargets = 1;
    ASSERT_LT(small.meshes[0].primitives[0].indexCount / 3, engine::kFewestTriangles);
    for (engine::Scene* s : {&skinned, &morphing, &small}) {
        const size_t indices = s->indices.size();
        engine::addLevelsOfDetail(*s);
        EXPECT_TRUE(s->meshes[0].primitives[0].levelsOfDetail.empty());
        EXPECT_EQ(s->indices.size(), indices);
    }
    engine::addLevelsOfDetail(scene);
    const std::vector<engine::LevelOfDetail> levels = scene.meshes[0].primitives[0].levelsOfDetail;
    const size_t indices = scene.indices.size();
    engine::addLevelsOfDetail(scene);
    EXPECT_EQ(scene.indices.size(), indices);
    ASSERT_EQ(scene.meshes[0].primitives[0].levelsOfDetail.size(), levels.size());
}

TEST(LevelsOfDetail, AListThatIndexesOutsideItsVerticesGetsNone) {
    engine::Scene scene = sphereScene();
    scene.indices[7] = 2;  // before the primitive's first vertex
    engine::addLevelsOfDetail(scene);
    EXPECT_TRUE(scene.meshes[0].primitives[0].levelsOfDetail.empty());
}

}  // namespace
