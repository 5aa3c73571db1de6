#include "scene_builder.h"

#include <glm/gtc/matrix_transform.hpp>

namespace test {

int SceneBuilder::addMaterial(const engine::Material& material) {
    scene_.materials.push_back(material);
    return int(scene_.materials.size()) - 1;
}

int SceneBuilder::addQuad(const glm::vec3& center, float size, const glm::vec3& normal, const glm::vec3& tangent,
                          int material, const glm::mat4& world) {
    const glm::vec3 n = glm::normalize(normal), t = glm::normalize(tangent), b = glm::cross(n, t);
    const float h = size * 0.5f;
    // uv u runs along t, v runs along -b (glTF: v grows down the image).
    const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    std::vector<engine::Vertex> vertices;
    for (const glm::vec2& c : corners) {
        engine::Vertex v;
        v.position = center + t * (c.x * h) + b * (c.y * h);
        v.normal = n;
        v.tangent = glm::vec4(t, 1.0f);
        v.uv0 = v.uv1 = glm::vec2((c.x + 1) * 0.5f, (1 - c.y) * 0.5f);
        vertices.push_back(v);
    }
    return addMesh(vertices, {0, 1, 2, 0, 2, 3}, material, world);
}

int SceneBuilder::addMesh(const std::vector<engine::Vertex>& vertices, const std::vector<uint32_t>& indices,
                          int material, const glm::mat4& world) {
    const uint32_t base = uint32_t(scene_.vertices.size());
    engine::Primitive primitive;
    primitive.firstIndex = uint32_t(scene_.indices.size());
    primitive.indexCount = uint32_t(indices.size());
    primitive.firstVertex = base;
    primitive.vertexCount = uint32_t(vertices.size());
    primitive.material = primitive.ownMaterial = material;
    for (const engine::Vertex& v : vertices) {
        scene_.vertices.push_back(v);
        primitive.bounds.extend(v.position);
    }
    for (uint32_t i : indices) scene_.indices.push_back(base + i);

    engine::Mesh mesh;
    mesh.name = "mesh" + std::to_string(scene_.meshes.size());
    mesh.primitives.push_back(primitive);
    scene_.meshes.push_back(mesh);

    engine::Node node;
    node.name = mesh.name;
    node.local = node.world = world;
    node.mesh = int(scene_.meshes.size()) - 1;
    scene_.nodes.push_back(node);
    scene_.meshInstances.push_back({int(scene_.nodes.size()) - 1, node.mesh, world});
    scene_.bounds.extend(primitive.bounds.transformed(world));
    return node.mesh;
}

int SceneBuilder::addTexture(const engine::Image& image) {
    scene_.images.push_back(image);
    scene_.textures.push_back({int(scene_.images.size()) - 1, -1});
    return int(scene_.textures.size()) - 1;
}

void SceneBuilder::addDirectionalLight(const glm::vec3& direction, float intensity, const glm::vec3& color) {
    test::addDirectionalLight(scene_, direction, intensity, color);
}

void addDirectionalLight(engine::Scene& scene, const glm::vec3& direction, float intensity, const glm::vec3& color) {
    engine::Light light;
    light.type = engine::Light::Type::Directional;
    light.intensity = intensity;
    light.color = color;
    scene.lights.push_back(light);
    // The light shines down its local -Z.
    glm::vec3 d = glm::normalize(direction);
    glm::vec3 up = std::abs(d.y) > 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    glm::mat4 world = glm::inverse(glm::lookAt(glm::vec3(0.0f), d, up));
    scene.lightInstances.push_back({-1, int(scene.lights.size()) - 1, world});
}

void SceneBuilder::addPointLight(const glm::vec3& position, float intensity, float range) {
    engine::Light light;
    light.type = engine::Light::Type::Point;
    light.intensity = intensity;
    light.range = range;
    scene_.lights.push_back(light);
    scene_.lightInstances.push_back({-1, int(scene_.lights.size()) - 1, glm::translate(glm::mat4(1.0f), position)});
}

engine::Material emissiveMaterial(const glm::vec3& emission) {
    engine::Material m;
    m.baseColorFactor = glm::vec4(0, 0, 0, 1);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 1.0f;
    m.emissiveFactor = emission;
    return m;
}

}  // namespace test
