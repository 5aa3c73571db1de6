#pragma once
// The default scene as a glTF document (gltf_writer): packs mesh data into
// one binary buffer, hands out indices for the objects it adds and keeps the
// node tree, which grows children after its nodes are made, until it is
// written. Numbers that describe the scene (transforms, factors) are rounded
// to six decimals on the way in so that the JSON stays short and readable.

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gltf_writer.h"
#include "mesh_data.h"
#include "verify.h"

namespace scenegen {

double round6(double value);
// Rounded, as a JSON array.
std::string roundedArray(const glm::vec3& v);
std::string roundedArray(const glm::vec4& v);

// The rotation that turns a node's -Z (where cameras and lights point)
// toward `direction`, keeping its +Y as close to world up as possible.
glm::quat facing(const glm::vec3& direction);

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

class DocumentBuilder {
public:
    explicit DocumentBuilder(const std::string& generator);

    Geometry addGeometry(const std::string& name, const MeshData& mesh);
    int addMesh(const std::string& name, const Geometry& geometry, int material);

    int addSampler(int minFilter, int magFilter, int wrapS, int wrapT);
    int addImage(const std::string& name, const std::string& uri);
    int addTexture(const std::string& name, int image, int sampler);
    // Materials, cameras and KHR_lights_punctual lights as glTF JSON objects.
    int addMaterial(const std::string& json);
    int addCamera(const std::string& json);
    int addLight(const std::string& json);

    // Nodes: TRS (identity parts left out of the file) or a matrix.
    int addNode(const std::string& name, const Transform& transform);
    int addMatrixNode(const std::string& name, const glm::mat4& matrix);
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

    // What the file must hold when read back.
    ExpectedContents contents() const;

    // Writes gltfPath and, next to it, binFileName with the binary buffer.
    // Throws std::runtime_error on failure.
    void write(const std::filesystem::path& gltfPath, const std::string& binFileName) const;

private:
    struct Node {
        std::string name;
        std::string placement;  // the transform's members, JSON
        int mesh = -1;
        int camera = -1;
        int light = -1;
        std::vector<int> children;
    };

    int addNode(Node node);
    template <typename T>
    int addAccessor(const std::string& name, const std::vector<T>& values, const std::string& type, int target,
                    const std::string& extra = "");
    void addAnimation(const std::string& name, int node, const std::string& path, const std::vector<float>& times,
                      int output);
    std::string json() const;

    gltf::GltfBuilder document_;
    std::vector<Node> nodes_;
    std::vector<int> roots_;
    std::vector<std::string> lights_;
    std::vector<std::string> extensionsUsed_;
};

}  // namespace scenegen
