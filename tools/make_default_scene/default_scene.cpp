#include "default_scene.h"

#include <array>
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "mesh_builders.h"
#include "scene_materials.h"

namespace scenegen {
namespace {

// glTF sampler enums.
constexpr int kLinear = 9729;
constexpr int kLinearMipmapLinear = 9987;
constexpr int kRepeat = 10497;
constexpr int kClampToEdge = 33071;

constexpr float kRoomSize = 12.0f;    // floor edge length, metres
constexpr float kWallHeight = 4.0f;

glm::quat yaw(float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(0.0f, 1.0f, 0.0f)); }

int addImageTexture(DocumentBuilder& builder, const TextureImage& image, int sampler) {
    const std::string name = image.fileName.substr(0, image.fileName.rfind('.'));
    return builder.addTexture(name, builder.addImage(name, image.fileName), sampler);
}

MaterialTextures addTextures(DocumentBuilder& builder, const DefaultSceneImages& images) {
    const int repeat = builder.addSampler(kLinearMipmapLinear, kLinear, kRepeat, kRepeat);
    const int clamp = builder.addSampler(kLinearMipmapLinear, kLinear, kClampToEdge, kClampToEdge);
    MaterialTextures t;
    t.floorBaseColor = addImageTexture(builder, images.floorBaseColor, repeat);
    t.brickBaseColor = addImageTexture(builder, images.brick.baseColor, repeat);
    t.brickNormal = addImageTexture(builder, images.brick.normal, repeat);
    t.crateBaseColor = addImageTexture(builder, images.crate.baseColor, clamp);
    t.crateMetalRoughness = addImageTexture(builder, images.crate.metalRoughness, clamp);
    t.crateOcclusion = addImageTexture(builder, images.crate.occlusion, clamp);
    t.crateNormal = addImageTexture(builder, images.crate.normal, clamp);
    t.latticeBaseColor = addImageTexture(builder, images.latticeBaseColor, clamp);
    t.reliefHeight = addImageTexture(builder, images.reliefHeight, clamp);
    return t;
}

MeshData makeRoomWalls() {
    // Back, left and right walls, all facing into the room; the front stays
    // open for the camera. Tangents are up x normal so the bricks stand upright.
    MeshData walls;
    const float half = kRoomSize * 0.5f;
    const float midHeight = kWallHeight * 0.5f;
    appendFace(walls, {{0.0f, midHeight, -half}, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f}, kRoomSize, kWallHeight});
    appendFace(walls, {{-half, midHeight, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, kRoomSize, kWallHeight});
    appendFace(walls, {{half, midHeight, 0.0f}, {-1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, kRoomSize, kWallHeight});
    return walls;
}

int addMeshNode(DocumentBuilder& builder, const std::string& name, const Transform& transform, int mesh) {
    const int node = builder.addNode(name, transform);
    builder.setMesh(node, mesh);
    return node;
}

// Two rows of five spheres on a two-step slate stand: red plastic on the
// low front step, gold on the high back step, so that both rows stay in view
// over the mirror sphere. Each row is a group scaled to the sphere radius
// holding unit spheres.
int addSphereShowcase(DocumentBuilder& builder, const Geometry& unitSphere, const DefaultMaterials& materials) {
    constexpr float kRadius = 0.4f;
    constexpr float kSpacing = 2.5f;  // in sphere radii: 1 m centre to centre
    constexpr float kStepWidth = 5.0f;
    constexpr float kStepDepth = 1.0f;
    constexpr float kFrontStepHeight = 0.3f;
    constexpr float kBackStepHeight = 0.8f;
    constexpr float kFrontZ = 0.5f;   // relative to the showcase
    constexpr float kBackZ = -0.5f;
    const glm::quat none(1.0f, 0.0f, 0.0f, 0.0f);

    const int showcase = builder.addNode("sphere_showcase", {{0.0f, 0.0f, -2.9f}});
    const auto addStep = [&](const std::string& name, float height, float z) {
        const int mesh = builder.addMesh(
            name, builder.addGeometry(name, makeBox({kStepWidth, height, kStepDepth})), materials.plinth);
        builder.addChild(showcase, addMeshNode(builder, name, {{0.0f, height * 0.5f, z}}, mesh));
    };
    addStep("plastic_step", kFrontStepHeight, kFrontZ);
    addStep("gold_step", kBackStepHeight, kBackZ);

    const int plasticRow =
        builder.addNode("plastic_row", {{0.0f, kFrontStepHeight + kRadius, kFrontZ}, none, glm::vec3(kRadius)});
    const int goldRow =
        builder.addNode("gold_row", {{0.0f, kBackStepHeight + kRadius, kBackZ}, none, glm::vec3(kRadius)});
    builder.addChild(showcase, plasticRow);
    builder.addChild(showcase, goldRow);

    for (size_t i = 0; i < kRowRoughness.size(); ++i) {
        const std::string label = roughnessLabel(kRowRoughness[i]);
        const glm::vec3 offset{(static_cast<float>(i) - 2.0f) * kSpacing, 0.0f, 0.0f};
        const int plasticMesh = builder.addMesh("sphere_red_plastic_rough_" + label, unitSphere, materials.plastic[i]);
        const int goldMesh = builder.addMesh("sphere_gold_rough_" + label, unitSphere, materials.gold[i]);
        builder.addChild(plasticRow, addMeshNode(builder, "plastic_sphere_rough_" + label, {offset}, plasticMesh));
        builder.addChild(goldRow, addMeshNode(builder, "gold_sphere_rough_" + label, {offset}, goldMesh));
    }
    return showcase;
}

// A KHR_lights_punctual light; `more` holds its range and, for a spot, its
// cone, each member after a comma.
std::string light(const std::string& name, const std::string& type, const glm::vec3& color, double intensity,
                  const std::string& more = "") {
    return R"({"name":")" + name + R"(","type":")" + type + R"(","color":)" + roundedArray(color) +
           R"(,"intensity":)" + gltf::number(intensity) + more + "}";
}

struct SpotDesc {
    std::string name;
    glm::vec3 color;
    double candela, range, innerConeAngle, outerConeAngle;
};

void addSpotLight(DocumentBuilder& builder, const SpotDesc& desc, const glm::vec3& position, const glm::vec3& target) {
    const std::string cone = R"(,"range":)" + gltf::number(desc.range) + R"(,"spot":{"innerConeAngle":)" +
                             gltf::number(desc.innerConeAngle) + R"(,"outerConeAngle":)" +
                             gltf::number(desc.outerConeAngle) + "}";
    const int node = builder.addNode(desc.name + "_light", {position, facing(target - position)});
    builder.setLight(node, builder.addLight(light(desc.name, "spot", desc.color, desc.candela, cone)));
    builder.addRootNode(node);
}

void addLights(DocumentBuilder& builder) {
    {
        // Key light from the front left, 30 degrees above the horizon: low
        // enough to rake across the bricks and the tiles.
        const float elevation = glm::radians(30.0f);
        const float azimuth = glm::radians(-40.0f);  // from +Z toward -X
        const glm::vec3 towardSun{std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                                  std::cos(azimuth) * std::cos(elevation)};
        const int node = builder.addNode("key_sun", {glm::vec3(0.0f, 6.0f, 0.0f), facing(-towardSun)});
        builder.setLight(node, builder.addLight(light("key_sun", "directional", {1.0f, 0.96f, 0.9f}, 3.0)));  // lux
        builder.addRootNode(node);
    }
    {
        // Warm fill above the crate and the glowing ring, on the left.
        const int node = builder.addNode("warm_point_light", {{-2.2f, 2.4f, 1.6f}});
        builder.setLight(node, builder.addLight(light("warm_point", "point", {1.0f, 0.62f, 0.3f}, 30.0,  // candela
                                                      R"(,"range":9.0)")));
        builder.addRootNode(node);
    }
    // Cool spot from high front right onto the glass sphere and the painted
    // block, leaving a visible pool of light on the floor.
    addSpotLight(builder, {"cool_spot", {0.75f, 0.85f, 1.0f}, 80.0, 14.0, 0.2, 0.4}, {3.0f, 3.6f, 3.0f},
                 {2.5f, 0.0f, 0.5f});
    // A warm wall-washer just above the relief plaque, shining down across it
    // so that the light grazes the bumps: their upper flanks catch it, the
    // lower ones fall dark.
    addSpotLight(builder, {"relief_grazer", {1.0f, 0.85f, 0.65f}, 12.0, 5.0, 0.6, 1.1},
                 {0.0f, 3.5f, -kRoomSize * 0.5f + 0.3f}, {0.0f, 2.0f, -kRoomSize * 0.5f});
}

void addCamera(DocumentBuilder& builder) {
    const std::string camera = R"({"name":"main_camera","type":"perspective","perspective":{"yfov":0.7,"aspectRatio":)" +
                               gltf::number(round6(16.0 / 9.0)) + R"(,"znear":0.1,"zfar":100.0}})";
    const glm::vec3 eye{0.0f, 2.9f, 6.0f};
    const glm::vec3 target{0.0f, 0.75f, -0.6f};
    const int node = builder.addNode("main_camera", {eye, facing(target - eye)});
    builder.setCamera(node, builder.addCamera(camera));
    builder.addRootNode(node);
}

}  // namespace

std::vector<const TextureImage*> DefaultSceneImages::all() const {
    return {&floorBaseColor,       &brick.baseColor,  &brick.normal, &crate.baseColor,  &crate.metalRoughness,
            &crate.occlusion,      &crate.normal,     &latticeBaseColor, &reliefHeight};
}

DefaultSceneImages makeDefaultSceneImages() {
    DefaultSceneImages images;
    images.floorBaseColor = makeFloorBaseColor(256);
    images.brick = makeBrickTextures(256);
    images.crate = makeCrateTextures(256);
    images.latticeBaseColor = makeLatticeBaseColor(256);
    images.reliefHeight = makeReliefHeight(512);
    return images;
}

void buildDefaultScene(DocumentBuilder& builder, const DefaultSceneImages& images) {
    const DefaultMaterials materials = addDefaultMaterials(builder, addTextures(builder, images));
    const Geometry unitSphere = builder.addGeometry("unit_sphere", makeSphere(1.0f, 64, 32));

    builder.addRootNode(addMeshNode(
        builder, "floor", {},
        builder.addMesh("floor_plane", builder.addGeometry("floor_plane", makeGroundPlane(kRoomSize, kRoomSize)),
                        materials.floorTiles)));
    builder.addRootNode(addMeshNode(
        builder, "room_walls", {},
        builder.addMesh("room_walls", builder.addGeometry("room_walls", makeRoomWalls()), materials.brickWall)));

    // Centre stage, where the live reflection probe of a reflective material
    // sees the whole room.
    builder.addRootNode(addMeshNode(builder, "mirror_sphere",
                                    {{0.0f, 0.7f, 0.9f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), glm::vec3(0.7f)},
                                    builder.addMesh("sphere_mirror", unitSphere, materials.mirror)));

    builder.addRootNode(addSphereShowcase(builder, unitSphere, materials));

    {
        // The crate is the one node given as a matrix.
        const glm::mat4 placement = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-2.5f, 0.5f, 0.7f)),
                                                glm::radians(32.0f), glm::vec3(0.0f, 1.0f, 0.0f));
        const int node = builder.addMatrixNode("riveted_crate", placement);
        builder.setMesh(node, builder.addMesh("crate_box", builder.addGeometry("crate_box", makeBox(glm::vec3(1.0f))),
                                              materials.crate));
        builder.addRootNode(node);
    }

    builder.addRootNode(addMeshNode(builder, "glass_sphere",
                                    {{2.1f, 0.5f, 1.5f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), glm::vec3(0.5f)},
                                    builder.addMesh("sphere_glass", unitSphere, materials.glass)));

    builder.addRootNode(addMeshNode(
        builder, "lattice_screen", {{-3.6f, 0.9f, -2.3f}, yaw(40.0f)},
        builder.addMesh("lattice_quad", builder.addGeometry("lattice_quad", makeQuad(1.8f, 1.8f)), materials.lattice)));

    {
        // Stood on edge (ring axis turned from +Y to +Z), then turned a little
        // so the camera sees the tube's curvature.
        const glm::quat upright = glm::angleAxis(glm::radians(90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
        constexpr float kRing = 0.3f, kTube = 0.08f;
        const int ring = addMeshNode(
            builder, "ember_ring", {{-1.25f, kRing + kTube, 1.9f}, yaw(25.0f) * upright},
            builder.addMesh("ember_torus", builder.addGeometry("ember_torus", makeTorus(kRing, kTube, 64, 24)),
                            materials.ember));
        builder.addRootNode(ring);
        // It spins once about the vertical every four seconds, in quarter
        // turns so that each step of the interpolation is unambiguous.
        std::vector<float> times;
        std::vector<glm::quat> rotations;
        for (int quarter = 0; quarter <= 4; ++quarter) {
            times.push_back(float(quarter));
            rotations.push_back(yaw(25.0f + 90.0f * float(quarter)) * upright);
        }
        builder.addRotationAnimation("ember_ring_spin", ring, times, rotations);
    }

    {
        // A ball circles above the mirror sphere, so that its reflection
        // visibly follows it from frame to frame; once round every 8 s.
        constexpr float kOrbit = 1.05f, kHeight = 1.75f;
        constexpr int kKeys = 32;
        const glm::vec3 centre(0.0f, kHeight, 0.9f);
        auto orbitPoint = [&](int key) {
            const float angle = glm::radians(-60.0f) + 2.0f * glm::pi<float>() * float(key) / kKeys;
            return centre + kOrbit * glm::vec3(std::cos(angle), 0.0f, std::sin(angle));
        };
        const int ball = addMeshNode(builder, "orbiting_ball",
                                     {orbitPoint(0), glm::quat(1.0f, 0.0f, 0.0f, 0.0f), glm::vec3(0.25f)},
                                     builder.addMesh("sphere_orbiting", unitSphere, materials.orbitingBall));
        builder.addRootNode(ball);
        std::vector<float> times;
        std::vector<glm::vec3> path;
        for (int key = 0; key <= kKeys; ++key) {
            times.push_back(8.0f * float(key) / kKeys);
            path.push_back(orbitPoint(key));
        }
        builder.addTranslationAnimation("orbiting_ball_circuit", ball, times, path);
    }

    {
        // Linear face colours: +X, -X, +Y, -Y, +Z, -Z.
        const std::array<glm::vec4, 6> faceColors = {{{0.9f, 0.35f, 0.05f, 1.0f},
                                                      {0.1f, 0.55f, 0.15f, 1.0f},
                                                      {0.95f, 0.8f, 0.1f, 1.0f},
                                                      {0.3f, 0.3f, 0.3f, 1.0f},
                                                      {0.1f, 0.3f, 0.85f, 1.0f},
                                                      {0.7f, 0.1f, 0.5f, 1.0f}}};
        builder.addRootNode(addMeshNode(
            builder, "painted_block", {{3.0f, 0.4f, -0.2f}, yaw(35.0f)},
            builder.addMesh("painted_block",
                            builder.addGeometry("painted_block", makeColoredBox(glm::vec3(0.8f), faceColors)),
                            materials.paintedBlock)));
    }

    // On the back wall above the sphere rows, a hand's breadth proud of the bricks.
    builder.addRootNode(addMeshNode(
        builder, "relief_plaque", {{0.0f, 2.45f, -kRoomSize * 0.5f + 0.02f}},
        builder.addMesh("relief_plaque", builder.addGeometry("relief_plaque", makeQuad(kReliefAspect, 1.0f)),
                        materials.relief)));

    addLights(builder);
    addCamera(builder);
}

}  // namespace scenegen
