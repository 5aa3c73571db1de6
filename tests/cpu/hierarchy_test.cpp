// Node transforms, the hierarchy, scene selection, instances and bounds.

#include <glm/gtc/matrix_transform.hpp>

#include "loader_test_support.h"

using namespace loader_test;

namespace {

GltfBuilder triangleModel() {
    GltfBuilder g;
    g.addPositions(kTriangle);
    g.addMesh(R"("POSITION":0)");
    return g;
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

void expectNear(const glm::vec3& actual, const glm::vec3& expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-5f);
    EXPECT_NEAR(actual.y, expected.y, 1e-5f);
    EXPECT_NEAR(actual.z, expected.z, 1e-5f);
}

std::string chain(int length) {
    std::string json = R"({"asset":{"version":"2.0"},"nodes":[)";
    for (int i = 0; i + 1 < length; ++i) {
        json += R"({"children":[)";
        json += std::to_string(i + 1);
        json += "]},";
    }
    json += "{}]}";
    return json;
}

}  // namespace

TEST(Hierarchy, TrsScalesThenRotatesThenTranslates) {
    TempDir dir;
    GltfBuilder g = triangleModel();
    // 90 degrees about +Z: xyzw = (0, 0, sin 45, cos 45).
    g.nodes.push_back(R"({"mesh":0,"translation":[1,2,3],"rotation":[0,0,0.70710678,0.70710678],"scale":[2,2,2]})");
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.nodes.size(), 1u);
    // (1,0,0) -> scale (2,0,0) -> rotate (0,2,0) -> translate (1,4,3).
    expectNear(apply(scene.nodes[0].world, {1, 0, 0}), {1, 4, 3});
    ASSERT_EQ(scene.meshInstances.size(), 1u);
    EXPECT_EQ(scene.meshInstances[0].node, 0);
    EXPECT_EQ(scene.meshInstances[0].mesh, 0);
    // The triangle's corners land on (1,2,3), (1,4,3), (-1,2,3).
    expectNear(scene.bounds.min, {-1, 2, 3});
    expectNear(scene.bounds.max, {1, 4, 3});
}

TEST(Hierarchy, MatrixIsColumnMajor) {
    TempDir dir;
    GltfBuilder g = triangleModel();
    g.nodes.push_back(R"({"mesh":0,"matrix":[2,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1]})");
    const engine::Scene scene = loadText(dir, g.json());
    expectNear(apply(scene.nodes[0].local, {1, 0, 0}), {7, 6, 7});
    expectNear(apply(scene.nodes[0].world, {0, 1, 0}), {5, 7, 7});
}

TEST(Hierarchy, WorldIsParentTimesLocal) {
    TempDir dir;
    GltfBuilder g = triangleModel();
    // Parent: 90 degrees about +Y, then (10,0,0); child at (0,0,1) in the parent.
    g.nodes.push_back(R"({"children":[1],"translation":[10,0,0],"rotation":[0,0.70710678,0,0.70710678]})");
    g.nodes.push_back(R"({"mesh":0,"translation":[0,0,1]})");
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.nodes.size(), 2u);
    EXPECT_EQ(scene.nodes[1].parent, 0);
    EXPECT_EQ(scene.nodes[0].children, std::vector<int>{1});
    // Rotating +Z by 90 degrees about +Y gives +X.
    expectNear(apply(scene.nodes[1].world, {0, 0, 0}), {11, 0, 0});
    const glm::mat4 expected = scene.nodes[0].world * scene.nodes[1].local;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(scene.nodes[1].world[c][r], expected[c][r], 1e-6f);
    ASSERT_EQ(scene.meshInstances.size(), 1u);
    EXPECT_EQ(scene.meshInstances[0].node, 1);
    expectNear(apply(scene.meshInstances[0].world, {0, 0, 0}), {11, 0, 0});
}

TEST(Hierarchy, UnnormalizedQuaternionIsNormalized) {
    TempDir dir;
    GltfBuilder g = triangleModel();
    g.nodes.push_back(R"({"mesh":0,"rotation":[0,0,2,2]})");
    const engine::Scene scene = loadText(dir, g.json());
    expectNear(apply(scene.nodes[0].world, {1, 0, 0}), {0, 1, 0});
}

TEST(Hierarchy, DefaultSceneIsTheSceneProperty) {
    TempDir dir;
    GltfBuilder g = triangleModel();
    g.nodes = {R"({"mesh":0})", R"({"mesh":0,"translation":[0,0,5]})"};
    g.scenes = {R"({"nodes":[0]})", R"({"nodes":[1]})"};
    g.extraMembers = R"("scene":1)";
    const engine::Scene chosen = loadText(dir, g.json());
    ASSERT_EQ(chosen.meshInstances.size(), 1u);
    EXPECT_EQ(chosen.meshInstances[0].node, 1);
    EXPECT_EQ(chosen.nodes.size(), 2u);  // every node, not only the scene's

    g.extraMembers.clear();
    const engine::Scene first = loadText(dir, g.json());
    ASSERT_EQ(first.meshInstances.size(), 1u);
    EXPECT_EQ(first.meshInstances[0].node, 0);
}

TEST(Hierarchy, WithoutScenesEveryRootIsShown) {
    TempDir dir;
    GltfBuilder g = triangleModel();
    g.nodes = {R"({"mesh":0,"children":[2]})", R"({"mesh":0})", R"({"mesh":0})"};
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.meshInstances.size(), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(scene.meshInstances[static_cast<size_t>(i)].node, i);  // node order
}

TEST(Hierarchy, NodesOutsideTheSceneHaveNoInstances) {
    TempDir dir;
    GltfBuilder g = triangleModel();
    g.nodes = {R"({"mesh":0})", R"({"mesh":0,"translation":[100,0,0]})"};
    g.scenes = {R"({"nodes":[0]})"};
    const engine::Scene scene = loadText(dir, g.json());
    ASSERT_EQ(scene.meshInstances.size(), 1u);
    EXPECT_LT(scene.bounds.max.x, 2.0f);
    expectNear(apply(scene.nodes[1].world, {0, 0, 0}), {100, 0, 0});
}

TEST(Hierarchy, EmptySceneHasEmptyBounds) {
    TempDir dir;
    const engine::Scene scene = loadText(dir, R"({"asset":{"version":"2.0"}})");
    EXPECT_TRUE(scene.bounds.empty());
    EXPECT_TRUE(scene.nodes.empty());
}

TEST(Hierarchy, BoundsTransformedCoversTheEightCorners) {
    engine::Bounds box;
    box.extend(glm::vec3(-1, -2, -3));
    box.extend(glm::vec3(1, 2, 3));
    const engine::Bounds turned = box.transformed(glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1}));
    expectNear(turned.min, {-2, -1, -3});
    expectNear(turned.max, {2, 1, 3});
    EXPECT_TRUE(engine::Bounds{}.transformed(glm::mat4(1.0f)).empty());
}

TEST(HierarchyErrors, CycleIsRejected) {
    TempDir dir;
    const std::string message =
        loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{},{"children":[2]},{"children":[1]}]})");
    EXPECT_NE(message.find("cycle"), std::string::npos) << message;
}

TEST(HierarchyErrors, NodeThatIsItsOwnChildIsRejected) {
    TempDir dir;
    const std::string message = loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{"children":[0]}]})");
    EXPECT_NE(message.find("node 0 is its own child"), std::string::npos) << message;
}

TEST(HierarchyErrors, NodeWithTwoParentsIsRejected) {
    TempDir dir;
    const std::string message =
        loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{"children":[2]},{"children":[2]},{"name":"kid"}]})");
    EXPECT_NE(message.find("node 2 ('kid') has two parents, node 0 and node 1"), std::string::npos) << message;
}

TEST(HierarchyErrors, ChildOutOfRangeIsRejected) {
    TempDir dir;
    const std::string message = loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{"children":[5]}]})");
    EXPECT_NE(message.find("node 0: child node 5 is out of range"), std::string::npos) << message;
}

TEST(HierarchyErrors, DepthLimitIsEnforced) {
    TempDir dir;
    engine::LoadOptions options;
    options.maxNodeDepth = 4;
    EXPECT_EQ(loadText(dir, chain(4), "four.gltf", options).nodes.size(), 4u);
    const std::string message = loadError(dir.write("five.gltf", chain(5)), options);
    EXPECT_NE(message.find("node 4 is 5 levels deep"), std::string::npos) << message;
}

TEST(HierarchyErrors, VeryDeepChainFailsWithoutRecursing) {
    TempDir dir;
    const std::string message = loadError(dir.write("deep.gltf", chain(10000)));
    EXPECT_NE(message.find("more than the 256 allowed"), std::string::npos) << message;
}

TEST(HierarchyErrors, SceneMustListRootNodes) {
    TempDir dir;
    const std::string message =
        loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{"children":[1]},{}],"scenes":[{"nodes":[1]}]})");
    EXPECT_NE(message.find("scene 0 lists node 1, which is not a root node"), std::string::npos) << message;
}

TEST(HierarchyErrors, SceneIndexOutOfRange) {
    TempDir dir;
    const std::string message =
        loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{}],"scenes":[{"nodes":[0]}],"scene":3})");
    EXPECT_NE(message.find("scene 3 is out of range"), std::string::npos) << message;
}

TEST(HierarchyErrors, NodeMeshOutOfRange) {
    TempDir dir;
    const std::string message = loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{"mesh":2}]})");
    EXPECT_NE(message.find("node 0: mesh 2 is out of range"), std::string::npos) << message;
}

TEST(HierarchyErrors, MalformedTransformsAreRejected) {
    TempDir dir;
    EXPECT_NE(loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{"rotation":[0,0,1]}]})")
                  .find("rotation has 3 numbers, expected 4"),
              std::string::npos);
    EXPECT_NE(loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{"rotation":[0,0,0,0]}]})")
                  .find("zero rotation quaternion"),
              std::string::npos);
    EXPECT_NE(loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{"matrix":[1,0,0,0,1]}]})")
                  .find("matrix of 5 numbers"),
              std::string::npos);
    EXPECT_NE(loadTextError(dir, R"({"asset":{"version":"2.0"},"nodes":[{"scale":[1e39,1,1]}]})")
                  .find("scale is not a finite number"),
              std::string::npos);
}

TEST(HierarchyErrors, OverflowingWorldTransformIsRejected) {
    TempDir dir;
    const std::string message = loadTextError(
        dir,
        R"({"asset":{"version":"2.0"},"nodes":[{"children":[1],"scale":[1e30,1e30,1e30]},{"scale":[1e30,1e30,1e30]}]})");
    EXPECT_NE(message.find("node 1 has a world transform that is not finite"), std::string::npos) << message;
}
