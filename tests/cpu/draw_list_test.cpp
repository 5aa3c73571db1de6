// What a pass draws (view/draw_list.h): culling, the probe owner left out,
// warm-up's one primitive per material, and the order of each list.

#include <gtest/gtest.h>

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

}  // namespace
