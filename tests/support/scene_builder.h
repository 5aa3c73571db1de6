#pragma once
// Builds small scenes in code for render tests whose expected pixels follow
// from geometry alone.

#include <vector>

#include <glm/glm.hpp>

#include "reflect/scene/scene.h"

namespace test {

class SceneBuilder {
public:
    int addMaterial(const engine::Material& material);
    // A square of side `size` centred at `center`, facing `normal` (its
    // tangent along `tangent`), uv (0,0) at the -tangent,+bitangent corner.
    int addQuad(const glm::vec3& center, float size, const glm::vec3& normal, const glm::vec3& tangent, int material,
                const glm::mat4& world = glm::mat4(1.0f));
    // Any triangle list; indices count from the mesh's first vertex.
    int addMesh(const std::vector<engine::Vertex>& vertices, const std::vector<uint32_t>& indices, int material,
                const glm::mat4& world = glm::mat4(1.0f));
    int addTexture(const engine::Image& image);  // with the glTF default sampler
    void addDirectionalLight(const glm::vec3& direction, float intensity, const glm::vec3& color = glm::vec3(1.0f));
    void addPointLight(const glm::vec3& position, float intensity, float range = 0.0f);
    // A light that adds nothing, so that the renderer's default light stays off.
    void addNoLight() { addDirectionalLight({0, -1, 0}, 0.0f); }

    engine::Scene build() const { return scene_; }
    engine::Scene& scene() { return scene_; }

private:
    engine::Scene scene_;
};

// A directional light shining along `direction`, added to any scene.
void addDirectionalLight(engine::Scene& scene, const glm::vec3& direction, float intensity,
                         const glm::vec3& color = glm::vec3(1.0f));

// A black, non-reflective material that shows only its emission.
engine::Material emissiveMaterial(const glm::vec3& emission);

}  // namespace test
