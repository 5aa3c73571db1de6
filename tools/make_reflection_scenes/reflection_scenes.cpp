#include "reflection_scenes.h"

#include <array>
#include <cmath>

#include "gltf_writer.h"
#include "mesh_builders.h"

namespace scenegen {
namespace {

// The room: x and z from -3 to 3, y from 0 to 3, tiles of half a metre.
constexpr float kHalfWidth = 3.0f;
constexpr float kHeight = 3.0f;
constexpr float kTile = 0.5f;

// One wall of tiles in checks of `light` and `dark`: its centre, the
// direction it faces (into the room), its tangent and its size.
void appendTiledWall(MeshData& mesh, const glm::vec3& centre, const glm::vec3& normal, const glm::vec3& tangent,
                     float width, float height, const glm::vec3& light, const glm::vec3& dark) {
    const glm::vec3 up = glm::cross(normal, tangent);
    const int columns = int(std::lround(width / kTile)), rows = int(std::lround(height / kTile));
    for (int row = 0; row < rows; ++row)
        for (int column = 0; column < columns; ++column) {
            const glm::vec3 tileCentre = centre + tangent * ((float(column) + 0.5f) * kTile - 0.5f * width) +
                                         up * ((float(row) + 0.5f) * kTile - 0.5f * height);
            appendFace(mesh, {tileCentre, normal, tangent, kTile, kTile},
                       glm::vec4((row + column) % 2 == 0 ? light : dark, 1.0f));
        }
}

MeshData makeTiledRoom() {
    MeshData room;
    const float w = 2.0f * kHalfWidth, h = kHeight, mid = 0.5f * kHeight;
    const auto wall = [&](const glm::vec3& centre, const glm::vec3& normal, const glm::vec3& tangent, float width,
                          float height, const glm::vec3& colour) {
        appendTiledWall(room, centre, normal, tangent, width, height, colour, colour * 0.55f);
    };
    wall({0, mid, -kHalfWidth}, {0, 0, 1}, {1, 0, 0}, w, h, {0.75f, 0.25f, 0.2f});    // back: brick red
    wall({0, mid, kHalfWidth}, {0, 0, -1}, {-1, 0, 0}, w, h, {0.25f, 0.6f, 0.3f});    // front: green
    wall({-kHalfWidth, mid, 0}, {1, 0, 0}, {0, 0, -1}, w, h, {0.25f, 0.35f, 0.75f});  // left: blue
    wall({kHalfWidth, mid, 0}, {-1, 0, 0}, {0, 0, 1}, w, h, {0.8f, 0.7f, 0.25f});     // right: ochre
    wall({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, w, w, {0.7f, 0.7f, 0.68f});                 // floor
    wall({0, kHeight, 0}, {0, -1, 0}, {1, 0, 0}, w, w, {0.85f, 0.85f, 0.85f});        // ceiling
    return room;
}

std::string metal(const std::string& name, const glm::vec3& colour, float roughness, bool reflective = false) {
    return R"({"name":")" + name + R"(","pbrMetallicRoughness":{"baseColorFactor":)" +
           roundedArray(glm::vec4(colour, 1.0f)) + R"(,"metallicFactor":1.0,"roughnessFactor":)" +
           gltf::number(round6(roughness)) + "}" + (reflective ? R"(,"extras":{"reflective":true})" : "") + "}";
}

std::string matte(const std::string& name, const glm::vec3& colour) {
    return R"({"name":")" + name + R"(","pbrMetallicRoughness":{"baseColorFactor":)" +
           roundedArray(glm::vec4(colour, 1.0f)) + R"(,"metallicFactor":0.0,"roughnessFactor":0.6}})";
}

const glm::vec3 kChrome{0.95f, 0.95f, 0.95f};

void addObject(DocumentBuilder& builder, const std::string& name, const Transform& transform, int mesh) {
    const int node = builder.addNode(name, transform);
    builder.setMesh(node, mesh);
    builder.addRootNode(node);
}

// The room, its light under the ceiling and the camera; returns the unit
// sphere's geometry for the scene's objects.
Geometry addRoom(DocumentBuilder& builder, const glm::vec3& eye, const glm::vec3& target) {
    const int walls =
        builder.addMaterial(R"({"name":"tiles","pbrMetallicRoughness":{"metallicFactor":0.0,"roughnessFactor":0.85}})");
    addObject(builder, "room", {}, builder.addMesh("room", builder.addGeometry("room", makeTiledRoom()), walls));

    builder.useExtension("KHR_lights_punctual");
    const int light = builder.addNode("ceiling_light", {glm::vec3(0.0f, kHeight - 0.3f, 0.0f)});
    builder.setLight(light, builder.addLight(R"({"name":"ceiling_light","type":"point","intensity":14.0})"));
    builder.addRootNode(light);

    const int camera = builder.addNode("camera", {eye, facing(target - eye)});
    builder.setCamera(camera, builder.addCamera(R"({"name":"camera","type":"perspective","perspective":{"yfov":0.8,)"
                                                R"("aspectRatio":)" +
                                                gltf::number(round6(16.0 / 9.0)) + R"(,"znear":0.05,"zfar":50.0}})"));
    builder.addRootNode(camera);
    return builder.addGeometry("unit_sphere", makeSphere(1.0f, 64, 32));
}

void buildMirrorRoom(DocumentBuilder& builder) {
    const Geometry sphere = addRoom(builder, {-0.4f, 1.3f, 0.9f}, {1.2f, 0.6f, -1.6f});
    addObject(builder, "mirror_sphere", {{1.6f, 0.6f, -1.8f}, {}, glm::vec3(0.6f)},
              builder.addMesh("mirror_sphere", sphere, builder.addMaterial(metal("chrome", kChrome, 0.02f))));
    addObject(builder, "red_box", {{-1.2f, 0.4f, -1.5f}},
              builder.addMesh("red_box", builder.addGeometry("box", makeBox(glm::vec3(0.8f))),
                              builder.addMaterial(matte("red", {0.8f, 0.1f, 0.08f}))));
    addObject(builder, "teal_ball", {{-0.3f, 0.35f, -1.4f}, {}, glm::vec3(0.35f)},
              builder.addMesh("teal_ball", sphere, builder.addMaterial(matte("teal", {0.1f, 0.6f, 0.6f}))));
}

void buildFacingMirrors(DocumentBuilder& builder) {
    const Geometry sphere = addRoom(builder, {1.8f, 1.5f, 0.9f}, {-2.95f, 1.35f, -0.7f});
    const int chrome = builder.addMaterial(metal("chrome", kChrome, 0.02f));
    const Geometry panel = builder.addGeometry("mirror_panel", makeQuad(2.4f, 1.6f));
    // Quads face +Z: turned a quarter round to face into the room from each side wall.
    const glm::quat towardPlusX = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    addObject(builder, "left_mirror", {{-2.95f, 1.4f, -0.5f}, towardPlusX},
              builder.addMesh("left_mirror", panel, chrome));
    addObject(builder, "right_mirror", {{2.95f, 1.4f, -0.5f}, glm::inverse(towardPlusX)},
              builder.addMesh("right_mirror", panel, chrome));
    addObject(builder, "yellow_ball", {{0.0f, 0.4f, -0.5f}, {}, glm::vec3(0.4f)},
              builder.addMesh("yellow_ball", sphere, builder.addMaterial(matte("yellow", {0.85f, 0.7f, 0.1f}))));
    addObject(builder, "purple_box", {{-0.9f, 0.3f, 0.6f}},
              builder.addMesh("purple_box", builder.addGeometry("box", makeBox(glm::vec3(0.6f))),
                              builder.addMaterial(matte("purple", {0.5f, 0.15f, 0.6f}))));
}

void buildConcaveMirror(DocumentBuilder& builder) {
    const Geometry sphere = addRoom(builder, {1.2f, 1.6f, 2.2f}, {0.0f, 1.3f, -2.5f});
    // Radius of curvature 2.5: the focus 1.25 in front of the pole.
    addObject(
        builder, "concave_mirror", {{0.0f, 1.4f, -2.7f}},
        builder.addMesh("concave_mirror", builder.addGeometry("spherical_cap", makeSphericalCap(2.5f, 0.6f, 96, 32)),
                        builder.addMaterial(metal("chrome", kChrome, 0.02f))));
    addObject(builder, "orange_ball", {{0.3f, 1.2f, -1.6f}, {}, glm::vec3(0.22f)},
              builder.addMesh("orange_ball", sphere, builder.addMaterial(matte("orange", {0.9f, 0.4f, 0.05f}))));
    addObject(builder, "blue_box", {{-0.8f, 0.3f, -1.0f}},
              builder.addMesh("blue_box", builder.addGeometry("box", makeBox(glm::vec3(0.6f))),
                              builder.addMaterial(matte("blue", {0.1f, 0.2f, 0.8f}))));
}

void buildRoughSpheres(DocumentBuilder& builder) {
    const Geometry sphere = addRoom(builder, {0.0f, 1.1f, 0.4f}, {0.0f, 0.4f, -2.3f});
    const std::array<float, 5> roughness = {0.05f, 0.2f, 0.35f, 0.5f, 0.7f};
    for (size_t i = 0; i < roughness.size(); ++i) {
        const std::string name = "gold_" + std::to_string(i);
        // Every sphere gets a probe, rough or not: the table measures its levels.
        const int material = builder.addMaterial(metal(name, {1.0f, 0.78f, 0.34f}, roughness[i], true));
        addObject(builder, name, {{-1.6f + 0.8f * float(i), 0.35f, -2.45f}, {}, glm::vec3(0.35f)},
                  builder.addMesh(name, sphere, material));
    }
}

}  // namespace

const std::vector<ReflectionScene>& reflectionScenes() {
    static const std::vector<ReflectionScene> scenes = {{"mirror_room", buildMirrorRoom},
                                                        {"facing_mirrors", buildFacingMirrors},
                                                        {"concave_mirror", buildConcaveMirror},
                                                        {"rough_spheres", buildRoughSpheres}};
    return scenes;
}

}  // namespace scenegen
