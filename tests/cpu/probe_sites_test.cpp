// Which objects get a live probe: by extras.reflective, by how mirror-like
// the material is, and by name from the command line.

#include <gtest/gtest.h>

#include "reflect/base/error.h"
#include "reflect/scene/probe_sites.h"

namespace {

// One node and instance per material, named after it.
engine::Scene sceneWith(const std::vector<engine::Material>& materials) {
    engine::Scene scene;
    for (size_t i = 0; i < materials.size(); ++i) {
        scene.materials.push_back(materials[i]);
        engine::Primitive primitive;
        primitive.indexCount = 3;
        primitive.material = int(i);
        primitive.bounds.extend(glm::vec3(-1.0f));
        primitive.bounds.extend(glm::vec3(1.0f));
        scene.meshes.push_back({materials[i].name, {primitive}});
        engine::Node node;
        node.name = materials[i].name;
        node.mesh = int(i);
        scene.nodes.push_back(node);
        scene.meshInstances.push_back({int(i), int(i), glm::mat4(1.0f)});
    }
    return scene;
}

engine::Material material(const std::string& name, float metallic, float roughness,
                          std::optional<bool> reflective = std::nullopt) {
    engine::Material m;
    m.name = name;
    m.metallicFactor = metallic;
    m.roughnessFactor = roughness;
    m.reflective = reflective;
    return m;
}

std::vector<std::string> names(const std::vector<engine::ProbeSite>& sites) {
    std::vector<std::string> out;
    for (const engine::ProbeSite& site : sites) out.push_back(site.name);
    return out;
}

TEST(ProbeSites, MirrorsAndReflectiveMaterialsGetProbes) {
    const engine::Scene scene = sceneWith({material("chrome", 1.0f, 0.05f), material("brushed", 1.0f, 0.4f),
                                           material("plastic", 0.0f, 0.0f), material("asked", 0.0f, 0.8f, true),
                                           material("refused", 1.0f, 0.0f, false)});
    EXPECT_EQ(names(engine::chooseProbeSites(scene, {})), (std::vector<std::string>{"chrome", "asked"}));
}

TEST(ProbeSites, NamesAddAndRemoveProbes) {
    const engine::Scene scene = sceneWith({material("chrome", 1.0f, 0.0f), material("plastic", 0.0f, 0.5f)});
    engine::ProbeOptions options;
    options.add = {"plastic"};
    options.remove = {"chrome"};
    EXPECT_EQ(names(engine::chooseProbeSites(scene, options)), (std::vector<std::string>{"plastic"}));
}

TEST(ProbeSites, UnknownNamesAndBadSizesAreErrors) {
    const engine::Scene scene = sceneWith({material("chrome", 1.0f, 0.0f)});
    engine::ProbeOptions unknown;
    unknown.add = {"teapot"};
    EXPECT_THROW(engine::chooseProbeSites(scene, unknown), engine::Error);
    engine::ProbeOptions tiny;
    tiny.size = engine::kMinProbeSize - 1;
    EXPECT_THROW(engine::chooseProbeSites(scene, tiny), engine::Error);
    engine::ProbeOptions huge;
    huge.size = engine::kMaxProbeSize + 1;
    EXPECT_THROW(engine::chooseProbeSites(scene, huge), engine::Error);
}

TEST(ProbeSites, BeyondTheLimitTheFirstProbesAreKept) {
    std::vector<engine::Material> mirrors;
    for (size_t i = 0; i < engine::kMaxProbes + 3; ++i) mirrors.push_back(material("m" + std::to_string(i), 1.0f, 0.0f));
    size_t left = 0;
    const std::vector<engine::ProbeSite> sites = engine::chooseProbeSites(sceneWith(mirrors), {}, &left);
    ASSERT_EQ(sites.size(), engine::kMaxProbes);
    EXPECT_EQ(sites.front().name, "m0");
    EXPECT_EQ(left, 3u);
}

TEST(ProbeSites, ProbeSitsAtTheCentreOfItsObjectsWorldBounds) {
    engine::Scene scene = sceneWith({material("chrome", 1.0f, 0.0f)});
    scene.meshInstances[0].world = glm::mat4(2.0f);
    scene.meshInstances[0].world[3] = glm::vec4(1.0f, 2.0f, 3.0f, 1.0f);
    scene.meshes[0].primitives[0].bounds.extend(glm::vec3(3.0f, 1.0f, 1.0f));  // now x spans -1..3
    const glm::vec3 centre = engine::instanceCentre(scene, scene.meshInstances[0]);
    EXPECT_EQ(centre, glm::vec3(3.0f, 2.0f, 3.0f));
}

}  // namespace
