#pragma once
// The CPU-side picture of a glTF scene: plain data, no Vulkan. The loader fills
// it; the GPU upload and the renderer read it.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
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
    bool operator==(const Sampler&) const = default;
};

// Decoded pixels, always 8-bit RGBA, rows top to bottom, tightly packed.
struct Image {
    std::string name;  // the glTF name, or its URI, for messages
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba8;
};

struct Texture {
    int image = -1;    // index into Scene::images; -1: none (materials drop such textures)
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
    // The occlusion is metallicRoughnessTexture's R (glTF's ORM packing),
    // which occlusionTexture then names too: shaders read the two in one
    // fetch (packOcclusion).
    bool occlusionInMetallicRoughness = false;
    TextureRef emissiveTexture;             // sRGB
    glm::vec3 emissiveFactor{0.0f};
    float emissiveStrength = 1.0f;          // KHR_materials_emissive_strength
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    bool unlit = false;                     // KHR_materials_unlit
    float ior = 1.5f;                       // KHR_materials_ior (0: glTF's "infinite", a dielectric of f0 1)
    float specularFactor = 1.0f;            // KHR_materials_specular
    TextureRef specularTexture;             // linear: A
    glm::vec3 specularColorFactor{1.0f};    // KHR_materials_specular (linear)
    TextureRef specularColorTexture;        // sRGB
    float transmissionFactor = 0.0f;        // KHR_materials_transmission (thin-walled)
    TextureRef transmissionTexture;         // linear: R
    // KHR_materials_clearcoat: a clear dielectric layer (f0 0.04) over the
    // material, with its own roughness and normal (the geometric normal
    // unless clearcoatNormalTexture is given).
    float clearcoatFactor = 0.0f;
    TextureRef clearcoatTexture;            // linear: R
    float clearcoatRoughnessFactor = 0.0f;
    TextureRef clearcoatRoughnessTexture;   // linear: G
    TextureRef clearcoatNormalTexture;      // linear
    float clearcoatNormalScale = 1.0f;
    // KHR_materials_volume: a transmissive body's thickness (in the mesh's
    // units; 0: a thin wall) and Beer's-law attenuation (colour left after
    // attenuationDistance, infinite: none).
    float thicknessFactor = 0.0f;
    TextureRef thicknessTexture;            // linear: G
    float attenuationDistance = std::numeric_limits<float>::infinity();
    glm::vec3 attenuationColor{1.0f};
    // extras.reflective: objects with this material get a live environment
    // probe (std::nullopt: decided by how mirror-like the material is).
    std::optional<bool> reflective;
};

// How a skinned vertex follows its skin: up to eight joints (indices into
// the skin's joint list, JOINTS_0 then JOINTS_1) with weights that sum to 1;
// unused slots weigh 0. The layout is the deformation shader's.
struct SkinInfluences {
    glm::uvec4 joints[2]{glm::uvec4(0), glm::uvec4(0)};
    glm::vec4 weights[2]{glm::vec4(0.0f), glm::vec4(0.0f)};
};
static_assert(sizeof(SkinInfluences) == 64, "SkinInfluences is shared with the deformation shader");

// One morph target's displacement of one vertex (xyz; w unused). The layout
// is the deformation shader's.
struct MorphDelta {
    glm::vec4 position{0.0f};
    glm::vec4 normal{0.0f};
    glm::vec4 tangent{0.0f};
};
static_assert(sizeof(MorphDelta) == 48, "MorphDelta is shared with the deformation shader");

// A simplified version of a primitive's triangle list, over the same
// vertices: Scene::indices[firstIndex, firstIndex + indexCount), and how far
// its surface strays from the full list's, in object space
// (addLevelsOfDetail).
struct LevelOfDetail {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    float error = 0.0f;
};

// A triangle list: indices (already offset into Scene::vertices) in
// Scene::indices[firstIndex, firstIndex + indexCount), using the vertices
// Scene::vertices[firstVertex, firstVertex + vertexCount).
struct Primitive {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    uint32_t firstVertex = 0;
    uint32_t vertexCount = 0;
    int material = -1;  // -1: the glTF default material (Scene::defaultMaterial)
    Bounds bounds;      // object space, undeformed
    // KHR_materials_variants: the material the file gives it, and each
    // variant's (variant index, material) where it names another.
    int ownMaterial = -1;
    std::vector<std::pair<int, int>> variantMaterials;
    // Simplified lists for drawing small, ever coarser; none unless
    // addLevelsOfDetail made them.
    std::vector<LevelOfDetail> levelsOfDetail;

    // Skinning (JOINTS_n and WEIGHTS_n): vertexCount entries from
    // Scene::skinInfluences[firstInfluence]; -1: the primitive has none.
    int64_t firstInfluence = -1;
    // Per joint slot of the skin, the undeformed bounds of the vertices it
    // moves (empty where it moves none): a posed primitive lies within the
    // union of these, each moved by its joint.
    std::vector<Bounds> jointBounds;
    // Morph targets: target t's delta of vertex v is
    // Scene::morphDeltas[firstMorphDelta + t * vertexCount + v].
    uint32_t morphTargets = 0;
    size_t firstMorphDelta = 0;
    std::vector<Bounds> morphDeltaBounds;  // per target, of its position deltas

    bool skinnable() const { return firstInfluence >= 0; }
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
    std::vector<float> weights;  // the morph targets' default weights (one per target)
};

// A glTF skin: the joint nodes and, for each, the matrix that takes the
// mesh's bind pose into that joint's space.
struct Skin {
    std::string name;
    std::vector<int> joints;  // node indices
    std::vector<glm::mat4> inverseBindMatrices;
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
    int skin = -1;  // with a mesh: the skin that poses it (the node's own transform is then ignored)
    // The morph target weights: node.weights, else the mesh's defaults, then
    // what animations set.
    std::vector<float> weights;
    int camera = -1;
    int light = -1;
    // extras.probeBox {"min": [x, y, z], "max": [x, y, z]}: the room, as a
    // world-space box, that the reflections of this node's probe are
    // projected onto (parallax correction).
    std::optional<Bounds> probeBox;
};

// One animated property of one node: keyframe times (ascending, seconds) and
// values (xyz, or a quaternion's xyzw). CubicSpline keys hold three values
// each: in-tangent, value, out-tangent. Morph weights keep theirs in
// `weights`, `weightCount` per value, in the same order.
struct AnimationChannel {
    enum class Path { Translation, Rotation, Scale, Weights };
    enum class Interpolation { Step, Linear, CubicSpline };
    int node = -1;
    Path path = Path::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;
    std::vector<glm::vec4> values;
    size_t weightCount = 0;
    std::vector<float> weights;
};

struct Animation {
    std::string name;
    std::vector<AnimationChannel> channels;
    float duration = 0.0f;  // the last keyframe time of any channel
};

// Flattened, world-space instances of the scene's (default scene's) nodes.
// A skinned instance's world is the identity: its joints place it.
struct MeshInstance {
    int node = -1;
    int mesh = -1;
    glm::mat4 world{1.0f};
    // The deformation as posed (updatePose): for a skinned instance each
    // joint's matrix (world from bind pose); with morph targets their
    // weights; and then each primitive's posed bounds in the space `world`
    // maps from. All empty for a rigid instance.
    std::vector<glm::mat4> jointMatrices;
    std::vector<float> morphWeights;
    std::vector<Bounds> posedBounds;

    bool deformed() const { return !posedBounds.empty(); }
    // The bounds of primitive `p` of the instance's mesh, in the space `world` maps from.
    const Bounds& bounds(const Mesh& mesh, size_t p) const {
        return deformed() ? posedBounds[p] : mesh.primitives[p].bounds;
    }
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
    std::vector<Skin> skins;
    std::vector<std::string> variants;  // KHR_materials_variants' names
    // Deformation inputs (see Primitive); released once on the GPU.
    std::vector<SkinInfluences> skinInfluences;
    std::vector<MorphDelta> morphDeltas;

    std::vector<MeshInstance> meshInstances;
    std::vector<CameraInstance> cameraInstances;  // in node order
    std::vector<LightInstance> lightInstances;
    Bounds bounds;  // world space, of all mesh instances

    std::vector<std::string> warnings;  // things skipped (non-triangle modes, ...)
};

}  // namespace engine
