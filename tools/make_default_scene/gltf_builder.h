#pragma once
// Assembles a tinygltf::Model: packs mesh data into one binary buffer and
// hands out indices for the objects it adds. Numbers that describe the scene
// (transforms, factors) are rounded to six decimals on the way in so that the
// JSON stays short and readable.

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <tiny_gltf.h>

#include "mesh_data.h"

namespace scenegen {

double round6(double value);
std::vector<double> rounded(const glm::vec3& v);
std::vector<double> rounded(const glm::vec4& v);

struct Transform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
};

// The accessors of one MeshData; several meshes may share them with
// different materials.
struct Geometry {
    int position = -1;
    int normal = -1;
    int tangent = -1;
    int texcoord0 = -1;
    int color0 = -1;  // -1: no COLOR_0
    int indices = -1;
};

class GltfBuilder {
public:
    explicit GltfBuilder(std::string generator);

    Geometry addGeometry(const std::string& name, const MeshData& mesh);
    int addMesh(const std::string& name, const Geometry& geometry, int material);

    int addSampler(const std::string& name, int minFilter, int magFilter, int wrapS, int wrapT);
    int addImage(const std::string& name, const std::string& uri);
    int addTexture(const std::string& name, int image, int sampler);
    int addMaterial(tinygltf::Material material);
    int addCamera(tinygltf::Camera camera);
    int addLight(tinygltf::Light light);

    // Nodes: TRS (identity parts left out of the file) or a matrix.
    int addNode(const std::string& name, const Transform& transform);
    int addMatrixNode(const std::string& name, const glm::mat4& matrix);
    tinygltf::Node& node(int index) { return model_.nodes.at(static_cast<size_t>(index)); }
    void setMesh(int node, int mesh);
    void setCamera(int node, int camera);
    void setLight(int node, int light);
    void addChild(int parent, int child);
    void addRootNode(int node);

    void useExtension(const std::string& name);

    // Looping animations turning `node` through `rotations`, or moving it
    // through `translations`, at `times` (seconds), linearly interpolated.
    void addRotationAnimation(const std::string& name, int node, const std::vector<float>& times,
                              const std::vector<glm::quat>& rotations);
    void addTranslationAnimation(const std::string& name, int node, const std::vector<float>& times,
                                 const std::vector<glm::vec3>& translations);

    const tinygltf::Model& model() const { return model_; }

    // Writes gltfPath and, next to it, binFileName with the binary buffer.
    // Throws std::runtime_error on failure.
    void write(const std::filesystem::path& gltfPath, const std::string& binFileName);

private:
    int addBufferView(const std::string& name, const void* data, size_t byteLength, int target);
    template <typename T>
    int addAccessor(const std::string& name, const std::vector<T>& values, int type, int target);
    void addAnimation(const std::string& name, int node, const std::string& path, const std::vector<float>& times,
                      int output);

    tinygltf::Model model_;
    std::vector<unsigned char> bin_;
};

}  // namespace scenegen
