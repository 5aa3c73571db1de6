#include "document_builder.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <tiny_gltf.h>

namespace scenegen {
namespace {

// bufferView targets.
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

std::string indexList(const std::vector<int>& indices) {
    std::vector<std::string> items;
    for (int index : indices) items.push_back(std::to_string(index));
    return gltf::array(items);
}

std::string numberArray(const std::vector<double>& values) {
    std::vector<std::string> items;
    for (double value : values) items.push_back(gltf::number(value));
    return gltf::array(items);
}

}  // namespace

glm::quat facing(const glm::vec3& direction) {
    return glm::quatLookAtRH(glm::normalize(direction), glm::vec3(0.0f, 1.0f, 0.0f));
}

double round6(double value) {
    const double r = std::round(value * 1e6) / 1e6;
    return r == 0.0 ? 0.0 : r;  // no "-0.0" in the JSON
}

std::string roundedArray(const glm::vec3& v) { return numberArray({round6(v.x), round6(v.y), round6(v.z)}); }

std::string roundedArray(const glm::vec4& v) {
    return numberArray({round6(v.x), round6(v.y), round6(v.z), round6(v.w)});
}

DocumentBuilder::DocumentBuilder(const std::string& generator) {
    document_.asset = R"({"version":"2.0","generator":)" + quoted(generator) + "}";
    document_.bufferName = "default_buffer";
}

template <typename T>
int DocumentBuilder::addAccessor(const std::string& name, const std::vector<T>& values, const std::string& type,
                                 int target, const std::string& extra) {
    // Every view starts on a 4-byte boundary, as float accessors require.
    const size_t byteLength = values.size() * sizeof(T);
    const size_t offset = document_.bin.appendBytes(values.data(), byteLength, 4);
    std::string viewMembers = R"("name":)" + quoted(name);
    if (target != 0) viewMembers += R"(,"target":)" + std::to_string(target);
    const int view = document_.addView(offset, byteLength, 0, viewMembers);
    const int componentType = std::is_same_v<T, uint16_t>   ? gltf::kUnsignedShort
                              : std::is_same_v<T, uint32_t> ? gltf::kUnsignedInt
                                                            : gltf::kFloat;
    return document_.addAccessorJson(view, componentType, values.size(), type, false,
                                     R"("name":)" + quoted(name) + extra);
}

void DocumentBuilder::addRotationAnimation(const std::string& name, int node, const std::vector<float>& times,
                                           const std::vector<glm::quat>& rotations) {
    std::vector<glm::vec4> xyzw;
    for (const glm::quat& q : rotations) xyzw.push_back(glm::vec4(q.x, q.y, q.z, q.w));
    addAnimation(name, node, "rotation", times, addAccessor(name + ".rotations", xyzw, "VEC4", 0));
}

void DocumentBuilder::addTranslationAnimation(const std::string& name, int node, const std::vector<float>& times,
                                              const std::vector<glm::vec3>& translations) {
    addAnimation(name, node, "translation", times, addAccessor(name + ".translations", translations, "VEC3", 0));
}

void DocumentBuilder::addAnimation(const std::string& name, int node, const std::string& path,
                                   const std::vector<float>& times, int output) {
    // glTF requires the bounds of an animation's input.
    const int input = addAccessor(
        name + ".times", times, "SCALAR", 0,
        R"(,"min":)" + numberArray({round6(times.front())}) + R"(,"max":)" + numberArray({round6(times.back())}));
    document_.animations.push_back(R"({"name":)" + quoted(name) + R"(,"samplers":[{"input":)" + std::to_string(input) +
                                   R"(,"output":)" + std::to_string(output) +
                                   R"(,"interpolation":"LINEAR"}],"channels":[{"sampler":0,"target":{"node":)" +
                                   std::to_string(node) + R"(,"path":)" + quoted(path) + "}}]}");
}

Geometry DocumentBuilder::addGeometry(const std::string& name, const MeshData& mesh) {
    const size_t n = mesh.positions.size();
    if (n == 0 || mesh.normals.size() != n || mesh.tangents.size() != n || mesh.uvs.size() != n ||
        (!mesh.colors.empty() && mesh.colors.size() != n) || mesh.indices.empty()) {
        throw std::runtime_error("mesh data for '" + name + "' has inconsistent attribute counts");
    }

    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // The bounds must enclose the stored floats exactly, so they are not rounded.
    const std::string bounds =
        R"(,"min":)" + numberArray({lo.x, lo.y, lo.z}) + R"(,"max":)" + numberArray({hi.x, hi.y, hi.z});

    Geometry g;
    g.position = addAccessor(name + ".POSITION", mesh.positions, "VEC3", kArrayBuffer, bounds);
    g.normal = addAccessor(name + ".NORMAL", mesh.normals, "VEC3", kArrayBuffer);
    g.tangent = addAccessor(name + ".TANGENT", mesh.tangents, "VEC4", kArrayBuffer);
    g.texcoord0 = addAccessor(name + ".TEXCOORD_0", mesh.uvs, "VEC2", kArrayBuffer);
    if (!mesh.colors.empty()) {
        g.color0 = addAccessor(name + ".COLOR_0", mesh.colors, "VEC4", kArrayBuffer);
    }
    if (n <= std::numeric_limits<uint16_t>::max()) {
        const std::vector<uint16_t> narrow(mesh.indices.begin(), mesh.indices.end());
        g.indices = addAccessor(name + ".indices", narrow, "SCALAR", kElementArrayBuffer);
    } else {
        g.indices = addAccessor(name + ".indices", mesh.indices, "SCALAR", kElementArrayBuffer);
    }
    return g;
}

int DocumentBuilder::addMesh(const std::string& name, const Geometry& geometry, int material) {
    std::string attributes = R"("POSITION":)" + std::to_string(geometry.position) + R"(,"NORMAL":)" +
                             std::to_string(geometry.normal) + R"(,"TANGENT":)" + std::to_string(geometry.tangent) +
                             R"(,"TEXCOORD_0":)" + std::to_string(geometry.texcoord0);
    if (geometry.color0 >= 0) {
        attributes += R"(,"COLOR_0":)" + std::to_string(geometry.color0);
    }
    document_.meshes.push_back(R"({"name":)" + quoted(name) + R"(,"primitives":[{"attributes":{)" + attributes +
                               R"(},"indices":)" + std::to_string(geometry.indices) + R"(,"material":)" +
                               std::to_string(material) + R"(,"mode":4}]})");
    return static_cast<int>(document_.meshes.size() - 1);
}

int DocumentBuilder::addSampler(int minFilter, int magFilter, int wrapS, int wrapT) {
    document_.samplers.push_back(R"({"minFilter":)" + std::to_string(minFilter) + R"(,"magFilter":)" +
                                 std::to_string(magFilter) + R"(,"wrapS":)" + std::to_string(wrapS) + R"(,"wrapT":)" +
                                 std::to_string(wrapT) + "}");
    return static_cast<int>(document_.samplers.size() - 1);
}

int DocumentBuilder::addImage(const std::string& name, const std::string& uri) {
    document_.images.push_back(R"({"name":)" + quoted(name) + R"(,"uri":)" + quoted(uri) + "}");
    return static_cast<int>(document_.images.size() - 1);
}

int DocumentBuilder::addTexture(const std::string& name, int image, int sampler) {
    document_.textures.push_back(R"({"name":)" + quoted(name) + R"(,"source":)" + std::to_string(image) +
                                 R"(,"sampler":)" + std::to_string(sampler) + "}");
    return static_cast<int>(document_.textures.size() - 1);
}

int DocumentBuilder::addMaterial(const std::string& json) {
    document_.materials.push_back(json);
    return static_cast<int>(document_.materials.size() - 1);
}

int DocumentBuilder::addCamera(const std::string& json) {
    document_.cameras.push_back(json);
    return static_cast<int>(document_.cameras.size() - 1);
}

int DocumentBuilder::addLight(const std::string& json) {
    useExtension("KHR_lights_punctual");
    lights_.push_back(json);
    return static_cast<int>(lights_.size() - 1);
}

int DocumentBuilder::addNode(Node node) {
    nodes_.push_back(std::move(node));
    return static_cast<int>(nodes_.size() - 1);
}

int DocumentBuilder::addNode(const std::string& name, const Transform& transform) {
    Node node{name};
    if (transform.translation != glm::vec3(0.0f)) {
        node.placement += R"(,"translation":)" + roundedArray(transform.translation);
    }
    const glm::quat q = glm::normalize(transform.rotation);
    if (q != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
        node.placement += R"(,"rotation":)" + roundedArray(glm::vec4(q.x, q.y, q.z, q.w));  // glTF order: x, y, z, w
    }
    if (transform.scale != glm::vec3(1.0f)) {
        node.placement += R"(,"scale":)" + roundedArray(transform.scale);
    }
    return addNode(std::move(node));
}

int DocumentBuilder::addMatrixNode(const std::string& name, const glm::mat4& matrix) {
    std::vector<double> elements;
    for (int column = 0; column < 4; ++column) {  // glTF matrices are column-major, as glm's
        for (int row = 0; row < 4; ++row) {
            elements.push_back(round6(matrix[column][row]));
        }
    }
    return addNode(Node{name, R"(,"matrix":)" + numberArray(elements)});
}

void DocumentBuilder::setMesh(int node, int mesh) { nodes_.at(size_t(node)).mesh = mesh; }

void DocumentBuilder::setCamera(int node, int camera) { nodes_.at(size_t(node)).camera = camera; }

void DocumentBuilder::setLight(int node, int light) { nodes_.at(size_t(node)).light = light; }

void DocumentBuilder::addChild(int parent, int child) { nodes_.at(size_t(parent)).children.push_back(child); }

void DocumentBuilder::addRootNode(int node) { roots_.push_back(node); }

void DocumentBuilder::useExtension(const std::string& name) {
    for (const std::string& used : extensionsUsed_) {
        if (used == name) {
            return;
        }
    }
    extensionsUsed_.push_back(name);
}

ExpectedContents DocumentBuilder::contents() const {
    return {nodes_.size(),           document_.meshes.size(), document_.materials.size(),
            document_.images.size(), lights_.size(),          document_.cameras.size()};
}

std::string DocumentBuilder::json() const {
    gltf::GltfBuilder document = document_;
    for (const Node& node : nodes_) {
        std::string json = R"({"name":)" + quoted(node.name) + node.placement;
        if (node.mesh >= 0) json += R"(,"mesh":)" + std::to_string(node.mesh);
        if (node.camera >= 0) json += R"(,"camera":)" + std::to_string(node.camera);
        if (node.light >= 0)
            json += R"(,"extensions":{"KHR_lights_punctual":{"light":)" + std::to_string(node.light) + "}}";
        if (!node.children.empty()) json += R"(,"children":)" + indexList(node.children);
        document.nodes.push_back(json + "}");
    }
    document.scenes.push_back(R"({"name":"default","nodes":)" + indexList(roots_) + "}");
    document.extraMembers = R"("scene":0)";
    if (!extensionsUsed_.empty()) {
        std::vector<std::string> names;
        for (const std::string& name : extensionsUsed_) names.push_back(quoted(name));
        document.extraMembers += R"(,"extensionsUsed":)" + gltf::array(names);
    }
    if (!lights_.empty()) {
        document.extraMembers +=
            R"(,"extensions":{"KHR_lights_punctual":{"lights":)" + gltf::array(lights_) + "}}";
    }
    return document.json();
}

void DocumentBuilder::write(const std::filesystem::path& gltfPath, const std::string& binFileName) const {
    // The committed file is tinygltf's pretty print (sorted keys, two-space
    // indents, every number as tinygltf writes it): tinygltf reads the
    // document and writes it out again, with the buffer as binFileName. The
    // PNGs are written separately: without an image loader and writer of its
    // own tinygltf keeps each image's uri and decodes or writes no pixels.
    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader([](tinygltf::Image*, int, std::string*, std::string*, int, int, const unsigned char*, int,
                           void*) { return true; },
                        nullptr);
    gltf.SetImageWriter(nullptr, nullptr);
    tinygltf::Model model;
    std::string error;
    std::string warning;
    const std::string text = json();
    if (!gltf.LoadASCIIFromString(&model, &error, &warning, text.data(), static_cast<unsigned int>(text.size()),
                                  gltfPath.parent_path().string()) ||
        !warning.empty()) {
        throw std::runtime_error("tinygltf does not read the scene's document: " + error + warning);
    }
    model.buffers.at(0).uri = binFileName;
    if (!gltf.WriteGltfSceneToFile(&model, gltfPath.string(), /*embedImages=*/false, /*embedBuffers=*/false,
                                   /*prettyPrint=*/true, /*writeBinary=*/false)) {
        throw std::runtime_error("cannot write " + gltfPath.string());
    }
}

}  // namespace scenegen
