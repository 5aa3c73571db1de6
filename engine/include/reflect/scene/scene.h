#pragma once
// The CPU-side picture of a glTF scene: plain data, no Vulkan. The loader fills
// it; the GPU upload and the renderer read it.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace engine {

struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};

    bool empty() const { return min.x > max.x; }
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Bounds& b) {
        if (!b.empty()) { extend(b.min); extend(b.max); }
    }
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 extent() const { return max - min; }
    Bounds transformed(const glm::mat4& m) const;  // bounds of the eight transformed corners
};

// One interleaved vertex layout for every primitive. Attributes the file lacks
// get their glTF defaults: uv (0,0), colour (1,1,1,1). tangent.w is the
// handedness sign (+1 or -1). Normal-mapped primitives without TANGENT get
// MikkTSpace tangents from the loader; elsewhere tangent.w may be 0 ("none"),
// and the shader then takes any frame around the normal.
struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec4 tangent{0.0f};
    glm::vec2 uv0{0.0f};
    glm::vec2 uv1{0.0f};
    glm::vec4 color{1.0f};
};
static_assert(sizeof(Vertex) == 72, "Vertex is shared with the vertex input layout");

enum class Filter { Nearest, Linear };
enum class MipmapMode { None, Nearest, Linear };  // None: sample level 0 only
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };

struct Sampler {
    Filter magFilter = Filter::Linear;
    Filter minFilter = Filter::Linear;
    MipmapMode mipmapMode = MipmapMode::Linear;
    Wrap wrapS = Wrap::Repeat;
    Wrap wrapT = Wrap::Repeat;
};

// Decoded pixels, always 8-bit RGBA, rows top to bottom, tightly packed.
struct Image {
    std::string name;  // the glTF name, or its URI, for messages
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba8;
};

struct Texture {
    int image = -1;    // index into Scene::images (always valid after loading)
    int sampler = -1;  // index into Scene::samplers; -1: the glTF default sampler
};

// A material's reference to a texture, with KHR_texture_transform folded in:
// uv' = transform * vec3(uv, 1), using the texture coordinate set texCoord.
struct TextureRef {
    int texture = -1;  // index into Scene::textures; -1: none
    int texCoord = 0;  // 0 or 1
    glm::mat3 transform{1.0f};

    bool present() const { return texture >= 0; }
};

enum class AlphaMode { Opaque, Mask, Blend };

struct Material {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    TextureRef baseColorTexture;            // sRGB
    float metallicFactor = 1.0f;
    float roughnessFactor = 1.0f;
    TextureRef metallicRoughnessTexture;    // linear: G = roughness, B = metallic
    TextureRef normalTexture;               // linear
    float normalScale = 1.0f;
    // A grey-scale height map (bump map) from the material's
    // extras.heightTexture; the loader derives normalTexture from it.
    TextureRef heightTexture;
    float heightStrength = 2.0f;
    TextureRef occlusionTexture;            // linear: R
    float occlusionStrength = 1.0f;
    TextureRef emissiveTexture;             // sRGB
    glm::vec3 emissiveFactor{0.0f};
    float emissiveStrength = 1.0f;          // KHR_materials_emissive_strength
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    // extras.reflective: objects with this material get a live environment
    // probe (std::nullopt: decided by how mirror-like the material is).
    std::optional<bool> reflective;
};

// A triangle list: indices (already offset into Scene::vertices) in
// Scene::indices[firstIndex, firstIndex + indexCount).
struct Primitive {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    int material = -1;  // -1: the glTF default material (Scene::defaultMaterial)
    Bounds bounds;      // object space
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
};

struct Camera {
    enum class Type { Perspective, Orthographic };
    std::string name;
    Type type = Type::Perspective;
    float yfov = 0.8f;         // radians (perspective)
    float aspectRatio = 0.0f;  // 0: use the output's aspect
    float xmag = 1.0f, ymag = 1.0f;  // half extents (orthographic)
    float znear = 0.1f;
    float zfar = 0.0f;         // 0: infinite (perspective only)
};

struct Light {
    enum class Type { Directional, Point, Spot };
    std::string name;
    Type type = Type::Directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;     // lux (directional) or candela (point, spot)
    float range = 0.0f;         // 0: infinite
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.785398163f;
};

struct Node {
    std::string name;
    // The rest pose as the file gives it: a matrix, or translation, rotation
    // and scale (which animations replace).
    bool hasMatrix = false;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    glm::mat4 local{1.0f};
    glm::mat4 world{1.0f};  // computed by the loader from the hierarchy
    int parent = -1;
    std::vector<int> children;
    int mesh = -1;
    int camera = -1;
    int light = -1;
};

// One animated property of one node: keyframe times (ascending, seconds) and
// values (xyz, or a quaternion's xyzw). CubicSpline keys hold three values
// each: in-tangent, value, out-tangent.
struct AnimationChannel {
    enum class Path { Translation, Rotation, Scale };
    enum class Interpolation { Step, Linear, CubicSpline };
    int node = -1;
    Path path = Path::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;
    std::vector<glm::vec4> values;
};

struct Animation {
    std::string name;
    std::vector<AnimationChannel> channels;
    float duration = 0.0f;  // the last keyframe time of any channel
};

// Flattened, world-space instances of the scene's (default scene's) nodes.
struct MeshInstance {
    int node = -1;
    int mesh = -1;
    glm::mat4 world{1.0f};
};
struct CameraInstance {
    int node = -1;
    int camera = -1;
    glm::mat4 world{1.0f};  // camera looks down its local -Z, +Y up
};
struct LightInstance {
    int node = -1;
    int light = -1;
    glm::mat4 world{1.0f};  // light points down its local -Z
};

struct Scene {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    Material defaultMaterial;
    std::vector<Texture> textures;
    std::vector<Sampler> samplers;
    std::vector<Image> images;
    std::vector<Node> nodes;
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    std::vector<Animation> animations;

    std::vector<MeshInstance> meshInstances;
    std::vector<CameraInstance> cameraInstances;  // in node order
    std::vector<LightInstance> lightInstances;
    Bounds bounds;  // world space, of all mesh instances

    std::vector<std::string> warnings;  // things skipped (non-triangle modes, ...)
};

}  // namespace engine
