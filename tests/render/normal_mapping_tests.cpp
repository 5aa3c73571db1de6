// Tangent-space normal mapping, checked against what the geometry says: the
// cosine law for a tilted normal, which side of a bump faces the light (on
// mirrored UVs too), and a diffuse term that ignores the camera.

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "gltf_files.h"
#include "reflect/load/height_to_normal.h"
#include "reflect/load/scene_loader.h"
#include "reflect/scene/camera.h"
#include "scene_builder.h"
#include "test_support.h"
#include "validation.h"

namespace {

constexpr float kPi = 3.14159265358979f;

engine::Image solidImage(uint32_t size, glm::u8vec4 texel) {
    engine::Image image{"solid", size, size, {}};
    for (uint32_t i = 0; i < size * size; ++i) image.rgba8.insert(image.rgba8.end(), {texel.r, texel.g, texel.b, texel.a});
    return image;
}

// A grey height map with one smooth round bump in the middle.
engine::Image bumpHeightMap(uint32_t size) {
    engine::Image image{"bump", size, size, {}};
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            float dx = (x + 0.5f) / size - 0.5f, dy = (y + 0.5f) / size - 0.5f;
            float r = std::sqrt(dx * dx + dy * dy) / 0.35f;
            auto h = uint8_t(r < 1.0f ? std::lround(255.0f * 0.5f * (1.0f + std::cos(kPi * r))) : 0);
            image.rgba8.insert(image.rgba8.end(), {h, h, h, 255});
        }
    return image;
}

engine::Material normalMapped(int normalTexture) {
    engine::Material m;
    m.baseColorFactor = glm::vec4(1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 1.0f;
    m.normalTexture.texture = normalTexture;
    return m;
}

// Only the Lambert term of the lights: what normal mapping changes.
test::RenderRequest diffuseRequest(uint32_t width, uint32_t height) {
    test::RenderRequest r;
    r.width = width;
    r.height = height;
    r.settings.tonemap = engine::Tonemap::None;
    r.settings.sky.intensity = 0.0f;
    r.settings.debugView = engine::DebugView::Diffuse;
    return r;
}

// Looking straight at the z = 0 plane, which spans [-halfWidth, halfWidth] in x.
engine::View orthographicFront(float halfWidth, float aspect) {
    engine::View view = engine::viewLookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0.5f, aspect, 0.1f, 10.0f);
    view.perspective = false;
    view.projection = engine::orthographicReverseZ(halfWidth, halfWidth / aspect, 0.1f, 10.0f);
    return view;
}

TEST(NormalMapping, ConstantTiltedNormalFollowsTheCosineLaw) {
    // A flat quad (tangent +X, bitangent +Y, normal +Z) whose normal map holds
    // one tilted normal everywhere: the Lambert term is E / pi * cos of the
    // angle between that normal and the light.
    struct Case {
        glm::u8vec4 texel;
        glm::vec3 toLight;
    };
    for (const Case& c : {Case{{200, 128, 220, 255}, {0, 0, 1}}, Case{{128, 60, 230, 255}, {0, 0.6f, 0.8f}},
                          Case{{40, 180, 200, 255}, {-0.7f, 0.1f, 0.7f}}, Case{{128, 128, 255, 255}, {0.5f, 0, 0.866f}}}) {
        test::SceneBuilder b;
        int texture = b.addTexture(solidImage(4, c.texel));
        b.addQuad({0, 0, 0}, 4.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(normalMapped(texture)));
        const float irradiance = 2.5f;
        b.addDirectionalLight(-c.toLight, irradiance);
        engine::Pixels p = test::render(b.build(), orthographicFront(1.0f, 1.0f), diffuseRequest(16, 16));

        glm::vec3 n = glm::normalize(glm::vec3(c.texel) / 255.0f * 2.0f - 1.0f);  // T, B, N are the world axes
        float expected = irradiance / kPi * std::max(0.0f, glm::dot(n, glm::normalize(c.toLight)));
        EXPECT_NEAR(test::pixelLinear(p, 8, 8).g, expected, std::max(0.004f, expected * 0.02f))
            << "texel " << int(c.texel.r) << "," << int(c.texel.g) << "," << int(c.texel.b);
    }
    EXPECT_VALIDATION_SILENT();
}

TEST(NormalMapping, NormalScaleTiltsTheNormalFurther) {
    // normalTexture.scale multiplies X and Y before renormalising.
    test::SceneBuilder b;
    int texture = b.addTexture(solidImage(4, {200, 128, 220, 255}));
    engine::Material m = normalMapped(texture);
    m.normalScale = 2.0f;
    b.addQuad({0, 0, 0}, 4.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(m));
    b.addDirectionalLight({0, 0, -1}, 2.5f);
    engine::Pixels p = test::render(b.build(), orthographicFront(1.0f, 1.0f), diffuseRequest(16, 16));
    glm::vec3 n = glm::vec3(200, 128, 220) / 255.0f * 2.0f - 1.0f;
    n.x *= 2.0f;
    n.y *= 2.0f;
    float expected = 2.5f / kPi * glm::normalize(n).z;
    EXPECT_NEAR(test::pixelLinear(p, 8, 8).g, expected, expected * 0.02f);
    EXPECT_VALIDATION_SILENT();
}

// Two unit squares side by side, x in [-1, 0] and [0, 1]; the right one's u
// runs backwards (its uvs are the left one's, mirrored about x = 0), as
// symmetric models share one half of a texture. With `tangents`, each half
// carries the frame its uvs imply: the mirrored half's tangent points -X
// (toward +u) with handedness -1, so that w * cross(N, T) still points +Y,
// up the image.
std::vector<engine::Vertex> mirroredQuadVertices(bool tangents) {
    std::vector<engine::Vertex> vertices;
    for (int half = 0; half < 2; ++half) {
        const float x0 = half == 0 ? -1.0f : 0.0f;
        for (int corner = 0; corner < 4; ++corner) {
            float x = x0 + ((corner == 1 || corner == 2) ? 1.0f : 0.0f), y = corner >= 2 ? 0.5f : -0.5f;
            engine::Vertex v;
            v.position = {x, y, 0.0f};
            v.normal = {0, 0, 1};
            float u = half == 0 ? x + 1.0f : 1.0f - x;
            v.uv0 = v.uv1 = {u, 0.5f - y};
            v.tangent = tangents ? glm::vec4(half == 0 ? 1.0f : -1.0f, 0, 0, half == 0 ? 1.0f : -1.0f) : glm::vec4(0.0f);
            vertices.push_back(v);
        }
    }
    return vertices;
}

const std::vector<uint32_t> kMirroredQuadIndices = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};

engine::Image bumpNormalMap() { return engine::heightToNormalMap(bumpHeightMap(64), 8.0f, engine::HeightBorder::Clamp); }

// Lambert brightness either side of each half's bump (centres x = -0.5 and
// +0.5), 0.15 world units toward and away from the light.
struct BumpSides {
    float towardLight[2];
    float awayFromLight[2];
};

BumpSides renderBumpSides(engine::Scene scene, const glm::vec3& toLight, const std::string& imageName) {
    test::addDirectionalLight(scene, -toLight, 3.0f);
    const uint32_t w = 128, h = 64;  // 64 pixels per world unit
    engine::Pixels p = test::render(scene, orthographicFront(1.0f, 2.0f), diffuseRequest(w, h));
    engine::writeImage(test::outputDir("normal_mapping_" + imageName) / (imageName + ".png"), p);
    glm::vec2 side = glm::normalize(glm::vec2(toLight.x, toLight.y)) * 0.15f;
    auto sample = [&](float x, float y) {
        uint32_t px = uint32_t((x + 1.0f) * 64.0f), py = uint32_t((0.5f - y) * 64.0f);
        return test::pixelLinear(p, px, py).g;
    };
    BumpSides s;
    for (int half = 0; half < 2; ++half) {
        float cx = half == 0 ? -0.5f : 0.5f;
        s.towardLight[half] = sample(cx + side.x, side.y);
        s.awayFromLight[half] = sample(cx - side.x, -side.y);
    }
    return s;
}

// A grazing light from +X, from +Y, then from -X: on each half, the bump's
// flank that faces the light is the brighter one. A wrong tangent sign or
// handedness on the mirrored half lights its bump from the wrong side.
void expectBumpsFaceTheLight(const engine::Scene& scene, const std::string& name) {
    int image = 0;
    for (glm::vec3 toLight : {glm::vec3(0.8f, 0.0f, 0.6f), glm::vec3(0.0f, 0.8f, 0.6f), glm::vec3(-0.8f, 0.0f, 0.6f)}) {
        BumpSides s = renderBumpSides(scene, toLight, name + "_" + std::to_string(image++));
        for (int half = 0; half < 2; ++half)
            EXPECT_GT(s.towardLight[half], s.awayFromLight[half] * 1.5f)
                << name << ": " << (half ? "mirrored" : "plain") << " half, light toward " << toLight.x << ","
                << toLight.y;
    }
}

TEST(NormalMapping, BumpsFaceTheLightOnBothHalvesOfMirroredUvsWithSuppliedTangents) {
    test::SceneBuilder b;
    int material = b.addMaterial(normalMapped(b.addTexture(bumpNormalMap())));
    b.addMesh(mirroredQuadVertices(true), kMirroredQuadIndices, material);
    expectBumpsFaceTheLight(b.build(), "mirrored_bumps_supplied");
    EXPECT_VALIDATION_SILENT();
}

TEST(NormalMapping, BumpsFaceTheLightUnderAMirroringNodeTransform) {
    // The same quad under a node that mirrors x: its triangles wind the other
    // way and its tangent frames flip handedness, as glTF says a negative
    // determinant does. The bumps must still face the light.
    test::SceneBuilder b;
    int material = b.addMaterial(normalMapped(b.addTexture(bumpNormalMap())));
    b.addMesh(mirroredQuadVertices(true), kMirroredQuadIndices, material, glm::scale(glm::mat4(1.0f), {-1, 1, 1}));
    expectBumpsFaceTheLight(b.build(), "mirrored_bumps_mirroring_node");
    EXPECT_VALIDATION_SILENT();
}

TEST(NormalMapping, BumpsFaceTheLightOnBothHalvesOfMirroredUvsWithGeneratedTangents) {
    // The same quad from a glTF file without TANGENT: the loader generates
    // MikkTSpace tangents, which must find the mirrored half's handedness.
    const std::filesystem::path dir = test::outputDir("normal_mapping_generated_tangents_files");
    engine::Image normals = bumpNormalMap();
    engine::writeImage(dir / "bumps.png", {normals.width, normals.height, normals.rgba8});
    test::MeshGltf mesh;
    mesh.vertices = mirroredQuadVertices(false);
    mesh.indices.assign(kMirroredQuadIndices.begin(), kMirroredQuadIndices.end());
    mesh.materialJson = R"({"pbrMetallicRoughness":{"metallicFactor":0},"normalTexture":{"index":0}})";
    mesh.imageUris = {"bumps.png"};
    engine::Scene scene = engine::loadScene(test::writeMeshGltf(dir, "mirrored", mesh));
    for (const engine::Vertex& v : scene.vertices) ASSERT_NE(v.tangent.w, 0.0f) << "tangents were not generated";
    expectBumpsFaceTheLight(scene, "mirrored_bumps_generated");
    EXPECT_VALIDATION_SILENT();
}

TEST(NormalMapping, HeightMapMaterialRendersAsTheToolsNormalMap) {
    // extras.heightTexture makes the loader derive the normal map itself; the
    // normalmap tool (engine::heightToNormalMap) gives the same map offline,
    // so both scenes must render identically. The default sampler repeats,
    // so the borders wrap.
    const std::filesystem::path dir = test::outputDir("normal_mapping_height_map_files");
    engine::Image height = bumpHeightMap(64);
    engine::writeImage(dir / "height.png", {height.width, height.height, height.rgba8});
    engine::Image normals = engine::heightToNormalMap(height, 5.0f, engine::HeightBorder::Wrap);
    engine::writeImage(dir / "normals.png", {normals.width, normals.height, normals.rgba8});

    test::MeshGltf mesh;
    mesh.vertices = mirroredQuadVertices(false);
    mesh.indices.assign(kMirroredQuadIndices.begin(), kMirroredQuadIndices.end());
    mesh.materialJson = R"({"pbrMetallicRoughness":{"metallicFactor":0},"extras":{"heightTexture":{"index":0,"strength":5}}})";
    mesh.imageUris = {"height.png"};
    engine::Scene fromHeight = engine::loadScene(test::writeMeshGltf(dir, "from_height", mesh));
    mesh.materialJson = R"({"pbrMetallicRoughness":{"metallicFactor":0},"normalTexture":{"index":0}})";
    mesh.imageUris = {"normals.png"};
    engine::Scene fromTool = engine::loadScene(test::writeMeshGltf(dir, "from_tool", mesh));

    test::RenderRequest request = diffuseRequest(128, 64);
    request.settings = engine::RenderSettings{};  // fully shaded, as a user sees it
    request.settings.sky.intensity = 0.3f;
    test::addDirectionalLight(fromHeight, {-0.6f, -0.3f, -0.7f}, 1.5f);
    test::addDirectionalLight(fromTool, {-0.6f, -0.3f, -0.7f}, 1.5f);
    engine::Pixels a = test::render(fromHeight, orthographicFront(1.0f, 2.0f), request);
    engine::Pixels b = test::render(fromTool, orthographicFront(1.0f, 2.0f), request);
    engine::writeImage(dir / "rendered_from_height.png", a);
    EXPECT_TRUE(a.rgba == b.rgba) << "the runtime height-map path differs from the tool's normal map";
    // And the bumps are there: the image is not flat.
    auto [lo, hi] = std::minmax_element(a.rgba.begin(), a.rgba.end());
    EXPECT_GT(int(*hi) - int(*lo), 60);
    EXPECT_VALIDATION_SILENT();
}

TEST(NormalMapping, DiffuseTermDoesNotDependOnTheCamera) {
    // The same bumpy quad seen from two places: the Lambert term at its
    // centre (where both cameras look) is the same. The light vectors come
    // per vertex in each vertex's tangent frame, so this also checks that
    // the camera does not leak into them.
    test::SceneBuilder b;
    int texture = b.addTexture(engine::heightToNormalMap(bumpHeightMap(64), 8.0f, engine::HeightBorder::Clamp));
    b.addQuad({0, 0, 0}, 2.0f, {0, 0, 1}, {1, 0, 0}, b.addMaterial(normalMapped(texture)));
    b.addDirectionalLight({-0.5f, -0.3f, -0.8f}, 3.0f);
    engine::Scene scene = b.build();
    test::RenderRequest request = diffuseRequest(33, 33);
    float atCentre[2];
    const glm::vec3 eyes[2] = {{0, 0, 3}, {1.5f, 1.0f, 2.2f}};
    for (int i = 0; i < 2; ++i) {
        engine::View view = engine::viewLookAt(eyes[i], {0.1f, 0.05f, 0}, {0, 1, 0}, glm::radians(30.0f), 1.0f);
        atCentre[i] = test::pixelLinear(test::render(scene, view, request), 16, 16).g;
    }
    EXPECT_GT(atCentre[0], 0.05f);
    EXPECT_NEAR(atCentre[0], atCentre[1], 0.01f);
    EXPECT_VALIDATION_SILENT();
}

}  // namespace
