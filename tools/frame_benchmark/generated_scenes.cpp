#include "generated_scenes.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "reflect/base/error.h"
#include "reflect/load/height_to_normal.h"
#include "reflect/load/scene_loader.h"
#include "walker.h"

namespace {

constexpr float kPi = glm::pi<float>();

struct MeshData {
    std::vector<engine::Vertex> vertices;
    std::vector<uint32_t> indices;
};

// glTF's bitangent, w * cross(normal, tangent), points toward decreasing v
// (up the texture); w is the sign that makes it so for a surface whose
// position grows along dPdv as v grows.
float handedness(const glm::vec3& normal, const glm::vec3& tangent, const glm::vec3& dPdv) {
    return glm::dot(glm::cross(normal, tangent), -dPdv) >= 0.0f ? 1.0f : -1.0f;
}

// A (columns + 1) x (rows + 1) vertex grid as two triangles per cell,
// counter-clockwise seen from the side the normals face when `position`
// grows along u to the right and v downward of that side.
void addGridIndices(MeshData& mesh, uint32_t columns, uint32_t rows) {
    for (uint32_t row = 0; row < rows; ++row)
        for (uint32_t column = 0; column < columns; ++column) {
            const uint32_t a = row * (columns + 1) + column, b = a + 1, c = a + columns + 1, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
        }
}

void addInstance(engine::Scene& scene, const std::string& name, const MeshData& data, int material,
                 const glm::mat4& world) {
    engine::Primitive primitive;
    primitive.firstIndex = uint32_t(scene.indices.size());
    primitive.indexCount = uint32_t(data.indices.size());
    primitive.material = primitive.ownMaterial = material;
    const uint32_t base = uint32_t(scene.vertices.size());
    for (const engine::Vertex& v : data.vertices) {
        scene.vertices.push_back(v);
        primitive.bounds.extend(v.position);
    }
    for (uint32_t i : data.indices) scene.indices.push_back(base + i);
    engine::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(primitive);
    scene.meshes.push_back(mesh);
    engine::Node node;
    node.name = name;
    node.hasMatrix = true;
    node.local = node.world = world;
    node.mesh = int(scene.meshes.size()) - 1;
    scene.nodes.push_back(node);
    scene.meshInstances.push_back({int(scene.nodes.size()) - 1, node.mesh, world});
    scene.bounds.extend(primitive.bounds.transformed(world));
}

int addTexture(engine::Scene& scene, engine::Image image) {
    scene.images.push_back(std::move(image));
    scene.textures.push_back({int(scene.images.size()) - 1, -1});
    return int(scene.textures.size()) - 1;
}

void addSun(engine::Scene& scene, const glm::vec3& direction, float intensity) {
    engine::Light light;
    light.name = "sun";
    light.intensity = intensity;
    scene.lights.push_back(light);
    const glm::vec3 d = glm::normalize(direction);
    const glm::mat4 world = glm::inverse(glm::lookAt(glm::vec3(0.0f), d, glm::vec3(0, 0, 1)));  // shines down -Z
    scene.lightInstances.push_back({-1, int(scene.lights.size()) - 1, world});
}

// An image whose texel (x, y) is colour(u, v) at the texel's centre.
template <typename Colour>
engine::Image makeImage(const std::string& name, uint32_t size, Colour colour) {
    engine::Image image;
    image.name = name;
    image.width = image.height = size;
    image.rgba8.resize(size_t(size) * size * 4);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const glm::vec4 c = glm::clamp(colour((x + 0.5f) / size, (y + 0.5f) / size), 0.0f, 1.0f);
            for (int i = 0; i < 4; ++i) image.rgba8[(size_t(y) * size + x) * 4 + i] = uint8_t(std::lround(c[i] * 255.0f));
        }
    return image;
}

// The (2, 3) torus knot's centre line.
glm::vec3 knotCurve(float t) {
    const float r = 2.0f + std::cos(3.0f * t);
    return {r * std::cos(2.0f * t), r * std::sin(2.0f * t), -std::sin(3.0f * t)};
}

MeshData torusKnot(uint32_t along, uint32_t around, float tubeRadius, float uvRepeat) {
    MeshData mesh;
    for (uint32_t i = 0; i <= along; ++i) {
        const float u = float(i) / along;
        const float t = u * 2.0f * kPi;
        const glm::vec3 centre = knotCurve(t);
        const glm::vec3 ahead = knotCurve(t + 1e-3f);
        const glm::vec3 forward = glm::normalize(ahead - centre);
        // A frame around the line: the classic choice, from the sum of two
        // nearby points, turns smoothly along the whole knot.
        const glm::vec3 side = glm::normalize(glm::cross(forward, ahead + centre));
        const glm::vec3 outward = glm::cross(side, forward);
        for (uint32_t j = 0; j <= around; ++j) {
            const float v = float(j) / around;
            const float angle = v * 2.0f * kPi;
            const glm::vec3 normal = std::cos(angle) * outward + std::sin(angle) * side;
            engine::Vertex vertex;
            vertex.position = centre + tubeRadius * normal;
            vertex.normal = normal;
            // Around the tube the position grows along dPdv; along it, u.
            const glm::vec3 dPdv = -std::sin(angle) * outward + std::cos(angle) * side;
            const glm::vec3 tangent = glm::normalize(forward - normal * glm::dot(normal, forward));
            vertex.tangent = glm::vec4(tangent, handedness(normal, tangent, dPdv));
            vertex.uv0 = vertex.uv1 = {u * uvRepeat, v};
            mesh.vertices.push_back(vertex);
        }
    }
    addGridIndices(mesh, around, along);
    return mesh;
}

MeshData sphere(float radius, uint32_t segments, uint32_t rings) {
    MeshData mesh;
    for (uint32_t ring = 0; ring <= rings; ++ring) {
        const float v = float(ring) / rings;
        const float polar = v * kPi;  // from the top
        for (uint32_t segment = 0; segment <= segments; ++segment) {
            const float u = float(segment) / segments;
            const float azimuth = u * 2.0f * kPi;
            const glm::vec3 normal(std::sin(polar) * std::sin(azimuth), std::cos(polar),
                                   std::sin(polar) * std::cos(azimuth));
            engine::Vertex vertex;
            vertex.position = radius * normal;
            vertex.normal = normal;
            const glm::vec3 tangent(std::cos(azimuth), 0.0f, -std::sin(azimuth));
            const glm::vec3 dPdv(std::cos(polar) * std::sin(azimuth), -std::sin(polar), std::cos(polar) * std::cos(azimuth));
            vertex.tangent = glm::vec4(tangent, handedness(normal, tangent, dPdv));
            vertex.uv0 = vertex.uv1 = {u, v};
            mesh.vertices.push_back(vertex);
        }
    }
    addGridIndices(mesh, segments, rings);
    return mesh;
}

// A square in the y = 0 plane facing +Y, its texture repeated `repeat` times.
MeshData floorSquare(float size, float repeat) {
    MeshData mesh;
    for (int row = 0; row <= 1; ++row)
        for (int column = 0; column <= 1; ++column) {
            engine::Vertex vertex;
            vertex.position = {(column - 0.5f) * size, 0.0f, (row - 0.5f) * size};
            vertex.normal = {0, 1, 0};
            vertex.tangent = glm::vec4(1, 0, 0, handedness({0, 1, 0}, {1, 0, 0}, {0, 0, 1}));
            vertex.uv0 = vertex.uv1 = {column * repeat, row * repeat};
            mesh.vertices.push_back(vertex);
        }
    // Seen from above, +u runs along +X and +v toward +Z (toward the viewer).
    mesh.indices = {0, 2, 1, 1, 2, 3};
    return mesh;
}

}  // namespace

engine::Scene torusKnotScene() {
    engine::Scene scene;
    const float tau = 2.0f * kPi;
    // Warm bands along the knot, fine cells across them.
    const int baseColor = addTexture(scene, makeImage("knot_basecolor", 512, [&](float u, float v) {
        const float band = 0.5f + 0.5f * std::sin(u * tau * 2.0f);
        const bool cell = (int(u * 16.0f) + int(v * 16.0f)) % 2 == 0;
        return glm::vec4(glm::mix(glm::vec3(0.75f, 0.32f, 0.12f), glm::vec3(0.95f, 0.78f, 0.35f), band) *
                             (cell ? 1.0f : 0.8f),
                         1.0f);
    }));
    // Round dimples, as a height map made a normal map the loader's way.
    const engine::Image height = makeImage("knot_height", 512, [&](float u, float v) {
        const float du = std::fmod(u * 16.0f, 1.0f) - 0.5f, dv = std::fmod(v * 16.0f, 1.0f) - 0.5f;
        const float h = std::clamp(1.0f - 5.0f * (du * du + dv * dv), 0.0f, 1.0f);
        return glm::vec4(glm::vec3(1.0f - h * h), 1.0f);
    });
    const int normal = addTexture(scene, engine::heightToNormalMap(height, 6.0f, engine::HeightBorder::Wrap));
    // Rougher in the dimples' rings: G roughness, B metallic.
    const int metallicRoughness = addTexture(scene, makeImage("knot_metal_rough", 256, [&](float u, float v) {
        const float ring = 0.5f + 0.5f * std::sin((u + v) * tau * 8.0f);
        return glm::vec4(0.0f, 0.35f + 0.4f * ring, 0.2f, 1.0f);
    }));
    engine::Material material;
    material.name = "knot_ceramic";
    material.baseColorTexture.texture = baseColor;
    material.normalTexture.texture = normal;
    material.metallicRoughnessTexture.texture = metallicRoughness;
    material.metallicFactor = 1.0f;
    material.roughnessFactor = 1.0f;
    scene.materials.push_back(material);
    // 1000 x 50 cells: 100,000 triangles.
    addInstance(scene, "torus_knot", torusKnot(1000, 50, 0.45f, 24.0f), 0, glm::mat4(1.0f));
    addSun(scene, {-0.4f, -1.0f, -0.6f}, 3.0f);
    return scene;
}

engine::Scene mirrorSpheresScene() {
    engine::Scene scene;
    const int tiles = addTexture(scene, makeImage("floor_tiles", 256, [](float u, float v) {
        const bool dark = (int(u * 8.0f) + int(v * 8.0f)) % 2 == 0;
        const float grout = (std::fmod(u * 8.0f, 1.0f) < 0.04f || std::fmod(v * 8.0f, 1.0f) < 0.04f) ? 0.5f : 1.0f;
        return glm::vec4((dark ? glm::vec3(0.18f, 0.2f, 0.24f) : glm::vec3(0.78f, 0.74f, 0.66f)) * grout, 1.0f);
    }));
    engine::Material floor;
    floor.name = "floor_tiles";
    floor.baseColorTexture.texture = tiles;
    floor.metallicFactor = 0.0f;
    floor.roughnessFactor = 0.7f;
    scene.materials.push_back(floor);
    // Four tints of mirror, all mirror-like enough for a probe.
    const glm::vec3 tints[4] = {{0.95f, 0.95f, 0.95f}, {0.95f, 0.78f, 0.45f}, {0.6f, 0.8f, 0.95f}, {0.95f, 0.6f, 0.6f}};
    for (int i = 0; i < 4; ++i) {
        engine::Material mirror;
        mirror.name = "mirror_" + std::to_string(i);
        mirror.baseColorFactor = glm::vec4(tints[i], 1.0f);
        mirror.metallicFactor = 1.0f;
        mirror.roughnessFactor = 0.05f;
        scene.materials.push_back(mirror);
    }
    addInstance(scene, "floor", floorSquare(12.0f, 6.0f), 0, glm::mat4(1.0f));
    const MeshData ball = sphere(0.6f, 48, 24);
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) {
            const glm::vec3 at((column - 1.5f) * 1.8f, 0.6f, (row - 1.5f) * 1.8f);
            addInstance(scene, "mirror_sphere_" + std::to_string(row * 4 + column), ball, 1 + (row + column) % 4,
                        glm::translate(glm::mat4(1.0f), at));
        }
    addSun(scene, {-0.5f, -1.0f, -0.4f}, 3.0f);
    return scene;
}

engine::Scene denseWalkerScene() {
    // Through the loader, as a file: the skin, its joints and the animations
    // are the loader's to build.
    const gltf::GltfBuilder document = walker::buildWalkerScene(8);
    struct TempDir {
        std::filesystem::path path =
            std::filesystem::temp_directory_path() / ("reflect-frame-benchmark-" + std::to_string(getpid()));
        ~TempDir() {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    } dir;
    std::filesystem::create_directories(dir.path);
    const std::filesystem::path path = dir.path / "walker.glb";
    {
        const std::vector<uint8_t> glb = gltf::encodeGlb(document.glbJson(), document.bin.bytes());
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));
        if (!out) throw engine::Error("cannot write " + path.string());
    }
    return engine::loadScene(path);
}
