// What a pass draws (view/draw_list.h): culling, the probe owner left out,
// warm-up's one primitive per material, and the order of each list.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "reflect/scene/camera.h"
#include "scene/draw_list.h"

namespace {

// Unit cubes on the x axis at the given positions, seen from z = 5 looking
// down -z: material 0 opaque, material 1 blended, material 2 alpha-masked.
struct Row {
    engine::Scene scene;
    engine::View view = engine::viewLookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 0.8f, 1.0f);
};

Row cubesAt(const std::vector<std::pair<glm::vec3, int>>& cubes) {
    Row row;
    engine::Scene& s = row.scene;
    s.materials.resize(3);
    s.materials[1].alphaMode = engine::AlphaMode::Blend;
    s.materials[2].alphaMode = engine::AlphaMode::Mask;
    for (const auto& [position, material] : cubes) {
        engine::Primitive primitive;
        primitive.indexCount = 36;
        primitive.material = material;
        primitive.bounds.extend(glm::vec3(-0.5f));
        primitive.bounds.extend(glm::vec3(0.5f));
        s.meshes.push_back({"cube", {primitive}});
        s.meshInstances.push_back({-1, int(s.meshes.size()) - 1, glm::translate(glm::mat4(1.0f), position)});
    }
    return row;
}

engine::DrawList draw(const Row& row, const engine::DrawPolicy& policy = {}) {
    return engine::buildDrawList(row.scene, row.view.projection * row.view.view, row.view.view, policy);
}

std::vector<uint32_t> instances(const std::vector<engine::DrawItem>& items) {
    std::vector<uint32_t> ids;
    for (const engine::DrawItem& item : items) ids.push_back(item.instance);
    return ids;
}

TEST(DrawList, LeavesOutWhatIsOutsideTheFrustumUnlessCullingIsOff) {
    const Row row = cubesAt({{{0, 0, 0}, 0}, {{0, 0, 10}, 0}, {{40, 0, 0}, 0}});  // visible, behind, far aside
    EXPECT_EQ(instances(draw(row).opaque), (std::vector<uint32_t>{0}));
    engine::DrawPolicy everything;
    everything.cull = false;
    EXPECT_EQ(instances(draw(row, everything).opaque), (std::vector<uint32_t>{1, 0, 2}));  // nearest first
}

TEST(DrawList, LeavesOutTheExcludedInstance) {
    const Row row = cubesAt({{{-1, 0, 0}, 0}, {{1, 0, 0}, 0}});
    engine::DrawPolicy policy;
    policy.excludedInstance = 0;
    EXPECT_EQ(instances(draw(row, policy).opaque), (std::vector<uint32_t>{1}));
}

// Opaque and masked surfaces nearest first, so that depth testing before
// shading rejects what they hide; blended ones farthest first, for "over".
TEST(DrawList, SortsOpaqueAndMaskedNearestFirstAndBlendedFarthestFirst) {
    const Row row = cubesAt(
        {{{-1, 0, -1}, 0}, {{0, 0, -3}, 1}, {{1, 0, 0}, 0}, {{0, 0, 1}, 1}, {{0, 1, -2}, 2}, {{0, -1, 0}, 2}});
    const engine::DrawList list = draw(row);
    EXPECT_EQ(instances(list.opaque), (std::vector<uint32_t>{2, 0}));
    EXPECT_EQ(instances(list.mask), (std::vector<uint32_t>{5, 4}));
    EXPECT_EQ(instances(list.blend), (std::vector<uint32_t>{1, 3}));
    EXPECT_GT(list.blend[0].depth, list.blend[1].depth);
    EXPECT_NEAR(list.blend[0].depth, 8.0f, 1e-4f);  // view-space distance of the centre
}

TEST(DrawList, WarmUpKeepsOnePrimitivePerMaterialEvenOutOfView) {
    const Row row = cubesAt({{{0, 0, 10}, 0}, {{0, 0, 0}, 0}, {{0, 0, 20}, 1}, {{0, 0, 0}, 1}, {{0, 0, 0}, 2}});
    engine::DrawPolicy warmUp;
    warmUp.cull = false;
    warmUp.onePerMaterial = true;
    const engine::DrawList list = draw(row, warmUp);
    EXPECT_EQ(instances(list.opaque), (std::vector<uint32_t>{0}));
    EXPECT_EQ(instances(list.mask), (std::vector<uint32_t>{4}));
    EXPECT_EQ(instances(list.blend), (std::vector<uint32_t>{2}));
}

// A probe's owner reflects its probe through a pipeline of its own: warm-up
// draws its material once for it and once for the rest.
TEST(DrawList, WarmUpKeepsTheInstancesKeptApartApart) {
    const Row row = cubesAt({{{0, 0, 0}, 0}, {{1, 0, 0}, 0}, {{2, 0, 0}, 0}, {{3, 0, 0}, 1}});
    engine::DrawPolicy warmUp;
    warmUp.cull = false;
    warmUp.onePerMaterial = true;
    warmUp.keptApart = {2, 3};
    const engine::DrawList list = draw(row, warmUp);
    EXPECT_EQ(instances(list.opaque), (std::vector<uint32_t>{0, 2}));
    EXPECT_EQ(instances(list.blend), (std::vector<uint32_t>{3}));
}

// A primitive's levels of detail (index ranges of nothing in particular: the
// list only chooses) straying 0.01, 0.02 and 0.04 units.
void giveLevels(engine::Scene& scene) {
    scene.indices.resize(309);
    for (engine::Mesh& mesh : scene.meshes)
        mesh.primitives[0].levelsOfDetail = {{100, 30, 0.01f}, {200, 18, 0.02f}, {300, 9, 0.04f}};
}

std::vector<uint32_t> firstIndices(const std::vector<engine::DrawItem>& items) {
    std::vector<uint32_t> firsts;
    for (const engine::DrawItem& item : items) firsts.push_back(item.firstIndex);
    return firsts;
}

// Gives every cube bounds of half-size `half` (the list only reads bounds).
void resizeBounds(Row& row, float half) {
    for (engine::Mesh& mesh : row.scene.meshes) mesh.primitives[0].bounds = {glm::vec3(-half), glm::vec3(half)};
}

// Tiny cubes straight ahead: a level strays error * pixelsPerUnit / distance
// pixels (the bounds are too small for their angular size to count). With a
// limit of one pixel of a view 100 pixels high, each level is first drawn at
// distance = error * pixelsPerUnit.
TEST(DrawList, DrawsTheCoarsestLevelOfDetailThatStraysAtMostTheLimit) {
    const float half = 0.005f, radius = half * std::sqrt(3.0f);
    const float pixelsPerUnit = 50.0f / std::tan(0.4f);
    const std::vector<float> nearest = {0.99f * 0.01f * pixelsPerUnit, 1.01f * 0.01f * pixelsPerUnit,
                                        1.01f * 0.02f * pixelsPerUnit, 1.01f * 0.04f * pixelsPerUnit,
                                        0.99f * 0.04f * pixelsPerUnit};
    std::vector<std::pair<glm::vec3, int>> cubes;
    for (float d : nearest) cubes.push_back({{0.0f, 0.0f, 5.0f - radius - d}, 0});
    Row row = cubesAt(cubes);
    resizeBounds(row, half);
    giveLevels(row.scene);
    engine::DrawPolicy policy;
    policy.detail = engine::detailLimit(1.0f, row.view.projection, 100);
    EXPECT_NEAR(policy.detail.pixelsPerUnit, pixelsPerUnit, 1e-3f);
    const engine::DrawList list = draw(row, policy);
    ASSERT_EQ(instances(list.opaque), (std::vector<uint32_t>{0, 1, 2, 4, 3}));
    EXPECT_EQ(firstIndices(list.opaque), (std::vector<uint32_t>{0, 100, 200, 200, 300}));
    EXPECT_EQ(list.opaque[0].indexCount, 36u);
    EXPECT_EQ(list.opaque[4].indexCount, 9u);
    // No limit draws the full lists; nor is a level reaching past the
    // scene's indices ever drawn.
    EXPECT_EQ(firstIndices(draw(row).opaque), (std::vector<uint32_t>{0, 0, 0, 0, 0}));
    row.scene.indices.resize(308);
    EXPECT_EQ(firstIndices(draw(row, policy).opaque), (std::vector<uint32_t>{0, 100, 200, 200, 200}));
    row.scene.indices.resize(309);

    // An instance twice the size strays twice as far: the last one draws
    // level 2; a deforming instance always draws its full list.
    row.scene.meshInstances[3].world = glm::scale(row.scene.meshInstances[3].world, glm::vec3(2.0f));
    row.scene.meshInstances[4].posedBounds = {row.scene.meshes[4].primitives[0].bounds};
    EXPECT_EQ(firstIndices(draw(row, policy).opaque), (std::vector<uint32_t>{0, 100, 200, 0, 200}));
}

TEST(DrawList, OffTheViewsAxisALevelOfDetailStraysFurtherOnScreen) {
    // Seen 20 degrees off the axis, a length across the view covers up to
    // 1 / cos^2 = 1.13 times the pixels it covers on the axis at the same
    // distance: the tiny cube whose level 3 strays 0.92 pixels straight
    // ahead draws level 2 there (with 1 / cos it would still draw level 3).
    const float half = 0.005f;
    const float pixelsPerUnit = 50.0f / std::tan(0.4f);
    const float distance = 0.04f * pixelsPerUnit / 0.92f;
    const float angle = glm::radians(20.0f);
    const glm::vec3 eye(0, 0, 5);
    Row row = cubesAt({{eye + distance * glm::vec3(0, 0, -1), 0},
                       {eye + distance * glm::vec3(std::sin(angle), 0, -std::cos(angle)), 0}});
    resizeBounds(row, half);
    giveLevels(row.scene);
    engine::DrawPolicy policy;
    policy.detail = engine::detailLimit(1.0f, row.view.projection, 100);
    const engine::DrawList list = draw(row, policy);
    ASSERT_EQ(list.opaque.size(), 2u);
    for (const engine::DrawItem& item : list.opaque)
        EXPECT_EQ(item.firstIndex, item.instance == 0 ? 300u : 200u) << "instance " << item.instance;

    // A large cube whose centre is 20 degrees off the axis and whose bounds
    // reach 20 degrees round it counts no wider than the view's corners
    // (30.9 degrees for this square view of 45.8: 1 / cos^2 = 1.36, where
    // 40 degrees would be 1.70). Its level 3 strays 0.65 pixels seen
    // straight ahead from its nearest point: 0.88 with the corners' angle,
    // so it is drawn (1.1 with 40 degrees would not be).
    const float reach = glm::radians(20.0f);
    const float nearest = 0.04f * pixelsPerUnit / 0.65f;
    const float centre = nearest / (1.0f - std::sin(reach));  // nearest = centre - radius, radius = centre sin(reach)
    Row large = cubesAt({{eye + centre * glm::vec3(std::sin(angle), 0, -std::cos(angle)), 0}});
    resizeBounds(large, centre * std::sin(reach) / std::sqrt(3.0f));
    giveLevels(large.scene);
    EXPECT_NEAR(policy.detail.cornerCosine, std::cos(std::atan(std::sqrt(2.0f) * std::tan(0.4f))), 1e-5f);
    EXPECT_EQ(firstIndices(draw(large, policy).opaque), (std::vector<uint32_t>{300}));
}

TEST(DrawList, WithinItsBoundsOrOrthographicTheLevelDoesNotDependOnDistance) {
    Row row = cubesAt({{{0, 0, 4.8f}, 0}});  // the eye is inside
    giveLevels(row.scene);
    engine::DrawPolicy policy;
    policy.detail = engine::detailLimit(100.0f, row.view.projection, 100);
    EXPECT_EQ(firstIndices(draw(row, policy).opaque), (std::vector<uint32_t>{0}));

    // Orthographic, 4 units high in 100 pixels: 25 pixels a unit anywhere.
    Row far = cubesAt({{{0, 0, -20}, 0}, {{1, 0, 0}, 0}});
    giveLevels(far.scene);
    far.view.projection = engine::orthographicReverseZ(2.0f, 2.0f, 0.1f, 100.0f);
    policy.detail = engine::detailLimit(0.5f, far.view.projection, 100);
    EXPECT_NEAR(policy.detail.pixelsPerUnit, 25.0f, 1e-4f);
    EXPECT_FALSE(policy.detail.perspective);
    EXPECT_EQ(firstIndices(draw(far, policy).opaque), (std::vector<uint32_t>{200, 200}));  // 0.02 * 25 = 0.5
}

}  // namespace
