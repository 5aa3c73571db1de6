// The room a probe's reflections are projected onto: fitted to the walls
// around the probe (furniture and open sides included), or read from a
// node's extras.probeBox.

#include <cmath>

#include <gtest/gtest.h>

#include "loader_test_support.h"
#include "reflect/scene/probe_box.h"
#include "reflect/scene/probe_sites.h"

using namespace loader_test;

namespace {

// A rectangle through `corner`, spanned by `u` and `v`, as its own mesh and
// instance (two triangles).
void addRectangle(engine::Scene& scene, const glm::vec3& corner, const glm::vec3& u, const glm::vec3& v) {
    engine::Primitive primitive;
    primitive.firstVertex = uint32_t(scene.vertices.size());
    primitive.vertexCount = 4;
    primitive.firstIndex = uint32_t(scene.indices.size());
    primitive.indexCount = 6;
    for (const glm::vec3& p : {corner, corner + u, corner + u + v, corner + v}) {
        engine::Vertex vertex;
        vertex.position = p;
        scene.vertices.push_back(vertex);
        primitive.bounds.extend(p);
    }
    for (uint32_t i : {0, 1, 2, 0, 2, 3}) scene.indices.push_back(primitive.firstVertex + i);
    scene.meshes.push_back({"rectangle", {primitive}});
    scene.meshInstances.push_back({-1, int(scene.meshes.size()) - 1, glm::mat4(1.0f)});
}

// An axis-aligned box's six sides, seen from inside and out alike.
void addRoom(engine::Scene& scene, const glm::vec3& lo, const glm::vec3& hi, bool withCeiling = true) {
    const glm::vec3 size = hi - lo;
    const glm::vec3 x(size.x, 0, 0), y(0, size.y, 0), z(0, 0, size.z);
    addRectangle(scene, lo, y, z);      // -X
    addRectangle(scene, lo + x, y, z);  // +X
    addRectangle(scene, lo, x, z);      // floor
    if (withCeiling) addRectangle(scene, lo + y, x, z);
    addRectangle(scene, lo, x, y);      // -Z
    addRectangle(scene, lo + z, x, y);  // +Z
}

void expectVec3Near(const glm::vec3& actual, const glm::vec3& expected, float tolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

}  // namespace

TEST(ProbeBox, FitsTheWallsOfAClosedRoomFromAnyPointInIt) {
    engine::Scene scene;
    addRoom(scene, {-3, 0, -2}, {5, 3, 4});
    for (const glm::vec3 centre : {glm::vec3(0, 1, 0), glm::vec3(4.5f, 2.5f, -1.5f)}) {
        const std::optional<engine::Bounds> box = engine::fitProbeBox(scene, -1, centre);
        ASSERT_TRUE(box);
        expectVec3Near(box->min, {-3, 0, -2}, 1e-4f);
        expectVec3Near(box->max, {5, 3, 4}, 1e-4f);
    }
}

TEST(ProbeBox, FurnitureInFrontOfAWallDoesNotPullTheWallIn) {
    engine::Scene scene;
    addRoom(scene, {-3, 0, -3}, {3, 3, 3});
    // A cabinet's face 1 from the probe, in the middle of its +X view.
    addRectangle(scene, {1, 0.65f, -0.35f}, {0, 0.7f, 0}, {0, 0, 0.7f});
    const std::optional<engine::Bounds> box = engine::fitProbeBox(scene, -1, {0, 1, 0});
    ASSERT_TRUE(box);
    EXPECT_NEAR(box->max.x, 3.0f, 1e-4f);
}

TEST(ProbeBox, SidesWithoutWallsStayOpenAndAnOwnerIsNotAWall) {
    engine::Scene scene;
    addRoom(scene, {-2, 0, -2}, {2, 2, 2}, false);
    // The owner: a plate right under the probe, which must not become the floor.
    addRectangle(scene, {-0.5f, 0.5f, -0.5f}, {1, 0, 0}, {0, 0, 1});
    const int owner = int(scene.meshInstances.size()) - 1;
    const std::optional<engine::Bounds> box = engine::fitProbeBox(scene, owner, {0, 1, 0});
    ASSERT_TRUE(box);
    EXPECT_NEAR(box->min.y, 0.0f, 1e-4f);
    EXPECT_EQ(box->max.y, engine::kOpenProbeBoxSide) << "no ceiling";
    EXPECT_NEAR(box->max.x, 2.0f, 1e-4f);

    // Just a floor: only the floor is a side.
    engine::Scene floorOnly;
    addRectangle(floorOnly, {-8, 0, -8}, {16, 0, 0}, {0, 0, 16});
    const std::optional<engine::Bounds> open = engine::fitProbeBox(floorOnly, -1, {0, 1, 0});
    ASSERT_TRUE(open);
    EXPECT_NEAR(open->min.y, 0.0f, 1e-4f);
    for (int axis : {0, 2}) {
        EXPECT_EQ(open->min[axis], -engine::kOpenProbeBoxSide);
        EXPECT_EQ(open->max[axis], engine::kOpenProbeBoxSide);
    }
    EXPECT_FALSE(engine::fitProbeBox(engine::Scene{}, -1, {0, 0, 0})) << "nothing around: no box";
}

TEST(ProbeBox, InstancesAreHitWhereTheirTransformPutsThem) {
    engine::Scene scene;
    addRectangle(scene, {-4, -4, 0}, {8, 0, 0}, {0, 8, 0});  // a wall at z = 0, moved to z = -2.5 below
    scene.meshInstances.back().world = glm::mat4(1.0f);
    scene.meshInstances.back().world[3] = glm::vec4(0, 0, -2.5f, 1);
    const std::optional<engine::Bounds> box = engine::fitProbeBox(scene, -1, {0, 0, 0});
    ASSERT_TRUE(box);
    EXPECT_NEAR(box->min.z, -2.5f, 1e-4f);
}

TEST(ProbeBox, ANodesProbeBoxIsReadAndChecked) {
    TempDir dir;
    auto document = [](const std::string& extras) {
        return R"({"asset":{"version":"2.0"},"nodes":[{"name":"mirror","extras":)" + extras + "}]}";
    };
    const engine::Scene scene = loadText(dir, document(R"({"probeBox":{"min":[-1,0,-2],"max":[3,2.5,4]}})"));
    ASSERT_TRUE(scene.nodes[0].probeBox);
    expectVec3Near(scene.nodes[0].probeBox->min, {-1, 0, -2}, 0.0f);
    expectVec3Near(scene.nodes[0].probeBox->max, {3, 2.5f, 4}, 0.0f);
    EXPECT_FALSE(loadText(dir, document(R"({"other":1})")).nodes[0].probeBox);
    expectTextError(dir, document(R"({"probeBox":[0,1]})"), "extras.probeBox is not an object");
    expectTextError(dir, document(R"({"probeBox":{"min":[0,0,0]}})"), "needs both min and max");
    expectTextError(dir, document(R"({"probeBox":{"min":[0,0],"max":[1,1,1]}})"), "is not an array of 3 numbers");
    expectTextError(dir, document(R"({"probeBox":{"min":[0,2,0],"max":[1,1,1]}})"), "min is not below max");
    expectTextError(dir, document(R"({"probeBox":{"min":[-3e38,0,0],"max":[1,1,1]}})"), "reaches beyond 1e18");
}

TEST(ProbeBox, AProbeTakesItsNodesBoxElseAFittedOneUnlessTurnedOff) {
    engine::Scene scene;
    addRoom(scene, {-2, 0, -2}, {2, 2, 2});
    engine::Material chrome;
    chrome.metallicFactor = 1.0f;
    chrome.roughnessFactor = 0.0f;
    scene.materials.push_back(chrome);
    addRectangle(scene, {-0.2f, 1, -0.2f}, {0.4f, 0, 0}, {0, 0.4f, 0});
    scene.meshes.back().primitives[0].material = 0;
    engine::Node node;
    node.name = "mirror";
    scene.nodes.push_back(node);
    scene.meshInstances.back().node = 0;

    engine::ProbeOptions options;
    std::vector<engine::ProbeSite> sites = engine::chooseProbeSites(scene, options);
    ASSERT_EQ(sites.size(), 1u);
    ASSERT_TRUE(sites[0].box);
    expectVec3Near(sites[0].box->max, {2, 2, 2}, 1e-4f);

    scene.nodes[0].probeBox = engine::Bounds{glm::vec3(-5), glm::vec3(5)};
    sites = engine::chooseProbeSites(scene, options);
    ASSERT_TRUE(sites[0].box);
    expectVec3Near(sites[0].box->max, glm::vec3(5), 0.0f);

    options.parallax = engine::ProbeParallax::None;
    EXPECT_FALSE(engine::chooseProbeSites(scene, options)[0].box);
}
