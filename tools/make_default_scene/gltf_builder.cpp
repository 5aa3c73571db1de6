#include "gltf_builder.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace scenegen {

double round6(double value) {
    const double r = std::round(value * 1e6) / 1e6;
    return r == 0.0 ? 0.0 : r;  // no "-0.0" in the JSON
}

std::vector<double> rounded(const glm::vec3& v) { return {round6(v.x), round6(v.y), round6(v.z)}; }

std::vector<double> rounded(const glm::vec4& v) {
    return {round6(v.x), round6(v.y), round6(v.z), round6(v.w)};
}

GltfBuilder::GltfBuilder(std::string generator) {
    model_.asset.version = "2.0";
    model_.asset.generator = std::move(generator);
    model_.scenes.emplace_back();
    model_.scenes[0].name = "default";
    model_.defaultScene = 0;
}

int GltfBuilder::addBufferView(const std::string& name, const void* data, size_t byteLength, int target) {
    // Every view starts on a 4-byte boundary, as float accessors require.
    while (bin_.size() % 4 != 0) {
        bin_.push_back(0);
    }
    tinygltf::BufferView view;
    view.name = name;
    view.buffer = 0;
    view.byteOffset = bin_.size();
    view.byteLength = byteLength;
    view.target = target;
    const auto* bytes = static_cast<const unsigned char*>(data);
    bin_.insert(bin_.end(), bytes, bytes + byteLength);
    model_.bufferViews.push_back(std::move(view));
    return static_cast<int>(model_.bufferViews.size() - 1);
}

template <typename T>
int GltfBuilder::addAccessor(const std::string& name, const std::vector<T>& values, int type, int target) {
    tinygltf::Accessor accessor;
    accessor.name = name;
    accessor.bufferView = addBufferView(name, values.data(), values.size() * sizeof(T), target);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = values.size();
    accessor.type = type;
    model_.accessors.push_back(std::move(accessor));
    return static_cast<int>(model_.accessors.size() - 1);
}

void GltfBuilder::addRotationAnimation(const std::string& name, int node, const std::vector<float>& times,
                                       const std::vector<glm::quat>& rotations) {
    std::vector<glm::vec4> xyzw;
    for (const glm::quat& q : rotations) xyzw.push_back(glm::vec4(q.x, q.y, q.z, q.w));
    addAnimation(name, node, "rotation", times, addAccessor(name + ".rotations", xyzw, TINYGLTF_TYPE_VEC4, 0));
}

void GltfBuilder::addTranslationAnimation(const std::string& name, int node, const std::vector<float>& times,
                                          const std::vector<glm::vec3>& translations) {
    addAnimation(name, node, "translation", times,
                 addAccessor(name + ".translations", translations, TINYGLTF_TYPE_VEC3, 0));
}

void GltfBuilder::addAnimation(const std::string& name, int node, const std::string& path,
                               const std::vector<float>& times, int output) {
    tinygltf::AnimationSampler sampler;
    sampler.input = addAccessor(name + ".times", times, TINYGLTF_TYPE_SCALAR, 0);
    // glTF requires the bounds of an animation's input.
    model_.accessors[size_t(sampler.input)].minValues = {round6(times.front())};
    model_.accessors[size_t(sampler.input)].maxValues = {round6(times.back())};
    sampler.output = output;
    sampler.interpolation = "LINEAR";
    tinygltf::AnimationChannel channel;
    channel.sampler = 0;
    channel.target_node = node;
    channel.target_path = path;
    tinygltf::Animation animation;
    animation.name = name;
    animation.samplers.push_back(std::move(sampler));
    animation.channels.push_back(std::move(channel));
    model_.animations.push_back(std::move(animation));
}

Geometry GltfBuilder::addGeometry(const std::string& name, const MeshData& mesh) {
    const size_t n = mesh.positions.size();
    if (n == 0 || mesh.normals.size() != n || mesh.tangents.size() != n || mesh.uvs.size() != n ||
        (!mesh.colors.empty() && mesh.colors.size() != n) || mesh.indices.empty()) {
        throw std::runtime_error("mesh data for '" + name + "' has inconsistent attribute counts");
    }

    Geometry g;
    g.position = addAccessor(name + ".POSITION", mesh.positions, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // The bounds must enclose the stored floats exactly, so they are not rounded.
    tinygltf::Accessor& positions = model_.accessors[static_cast<size_t>(g.position)];
    positions.minValues = {lo.x, lo.y, lo.z};
    positions.maxValues = {hi.x, hi.y, hi.z};

    g.normal = addAccessor(name + ".NORMAL", mesh.normals, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
    g.tangent = addAccessor(name + ".TANGENT", mesh.tangents, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
    g.texcoord0 = addAccessor(name + ".TEXCOORD_0", mesh.uvs, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER);
    if (!mesh.colors.empty()) {
        g.color0 = addAccessor(name + ".COLOR_0", mesh.colors, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
    }

    tinygltf::Accessor indices;
    indices.name = name + ".indices";
    indices.type = TINYGLTF_TYPE_SCALAR;
    indices.count = mesh.indices.size();
    if (n <= std::numeric_limits<uint16_t>::max()) {
        const std::vector<uint16_t> narrow(mesh.indices.begin(), mesh.indices.end());
        indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        indices.bufferView = addBufferView(indices.name, narrow.data(), narrow.size() * sizeof(uint16_t),
                                           TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    } else {
        indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        indices.bufferView = addBufferView(indices.name, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t),
                                           TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    }
    model_.accessors.push_back(std::move(indices));
    g.indices = static_cast<int>(model_.accessors.size() - 1);
    return g;
}

int GltfBuilder::addMesh(const std::string& name, const Geometry& geometry, int material) {
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = geometry.position;
    primitive.attributes["NORMAL"] = geometry.normal;
    primitive.attributes["TANGENT"] = geometry.tangent;
    primitive.attributes["TEXCOORD_0"] = geometry.texcoord0;
    if (geometry.color0 >= 0) {
        primitive.attributes["COLOR_0"] = geometry.color0;
    }
    primitive.indices = geometry.indices;
    primitive.material = material;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;

    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(primitive));
    model_.meshes.push_back(std::move(mesh));
    return static_cast<int>(model_.meshes.size() - 1);
}

int GltfBuilder::addSampler(const std::string& name, int minFilter, int magFilter, int wrapS, int wrapT) {
    tinygltf::Sampler sampler;
    sampler.name = name;
    sampler.minFilter = minFilter;
    sampler.magFilter = magFilter;
    sampler.wrapS = wrapS;
    sampler.wrapT = wrapT;
    model_.samplers.push_back(std::move(sampler));
    return static_cast<int>(model_.samplers.size() - 1);
}

int GltfBuilder::addImage(const std::string& name, const std::string& uri) {
    tinygltf::Image image;
    image.name = name;
    image.uri = uri;
    model_.images.push_back(std::move(image));
    return static_cast<int>(model_.images.size() - 1);
}

int GltfBuilder::addTexture(const std::string& name, int image, int sampler) {
    tinygltf::Texture texture;
    texture.name = name;
    texture.source = image;
    texture.sampler = sampler;
    model_.textures.push_back(std::move(texture));
    return static_cast<int>(model_.textures.size() - 1);
}

int GltfBuilder::addMaterial(tinygltf::Material material) {
    model_.materials.push_back(std::move(material));
    return static_cast<int>(model_.materials.size() - 1);
}

int GltfBuilder::addCamera(tinygltf::Camera camera) {
    model_.cameras.push_back(std::move(camera));
    return static_cast<int>(model_.cameras.size() - 1);
}

int GltfBuilder::addLight(tinygltf::Light light) {
    model_.lights.push_back(std::move(light));
    return static_cast<int>(model_.lights.size() - 1);
}

int GltfBuilder::addNode(const std::string& name, const Transform& transform) {
    tinygltf::Node node;
    node.name = name;
    if (transform.translation != glm::vec3(0.0f)) {
        node.translation = rounded(transform.translation);
    }
    const glm::quat q = glm::normalize(transform.rotation);
    if (q != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
        node.rotation = {round6(q.x), round6(q.y), round6(q.z), round6(q.w)};  // glTF order: x, y, z, w
    }
    if (transform.scale != glm::vec3(1.0f)) {
        node.scale = rounded(transform.scale);
    }
    model_.nodes.push_back(std::move(node));
    return static_cast<int>(model_.nodes.size() - 1);
}

int GltfBuilder::addMatrixNode(const std::string& name, const glm::mat4& matrix) {
    tinygltf::Node node;
    node.name = name;
    for (int column = 0; column < 4; ++column) {  // glTF matrices are column-major, as glm's
        for (int row = 0; row < 4; ++row) {
            node.matrix.push_back(round6(matrix[column][row]));
        }
    }
    model_.nodes.push_back(std::move(node));
    return static_cast<int>(model_.nodes.size() - 1);
}

void GltfBuilder::setMesh(int node, int mesh) { this->node(node).mesh = mesh; }

void GltfBuilder::setCamera(int node, int camera) { this->node(node).camera = camera; }

void GltfBuilder::setLight(int node, int light) {
    // tinygltf 2.7 has no node field for lights: the reference is the
    // node-level KHR_lights_punctual extension object.
    tinygltf::Value::Object reference;
    reference["light"] = tinygltf::Value(light);
    this->node(node).extensions["KHR_lights_punctual"] = tinygltf::Value(std::move(reference));
}

void GltfBuilder::addChild(int parent, int child) { node(parent).children.push_back(child); }

void GltfBuilder::addRootNode(int node) { model_.scenes[0].nodes.push_back(node); }

void GltfBuilder::useExtension(const std::string& name) {
    for (const std::string& used : model_.extensionsUsed) {
        if (used == name) {
            return;
        }
    }
    model_.extensionsUsed.push_back(name);
}

void GltfBuilder::write(const std::filesystem::path& gltfPath, const std::string& binFileName) {
    model_.buffers.clear();
    tinygltf::Buffer buffer;
    buffer.name = "default_buffer";
    buffer.uri = binFileName;
    buffer.data = bin_;
    model_.buffers.push_back(std::move(buffer));

    tinygltf::TinyGLTF writer;
    // The PNGs are written separately; without an image writer tinygltf
    // keeps each image's uri and writes no pixels of its own.
    writer.SetImageWriter(nullptr, nullptr);
    if (!writer.WriteGltfSceneToFile(&model_, gltfPath.string(), /*embedImages=*/false,
                                     /*embedBuffers=*/false, /*prettyPrint=*/true, /*writeBinary=*/false)) {
        throw std::runtime_error("cannot write " + gltfPath.string());
    }
}

}  // namespace scenegen
